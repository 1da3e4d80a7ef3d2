// The converter page: reads the form, asks the WebAssembly core (qf_convert, web/converter.cpp)
// and writes every output, its convention, the gimbal-lock flag and the picture. The form's state
// is kept in the URL fragment (#from=quat&convention=frame&...&values=...), so a link reproduces it.
"use strict";

const fields = ["from", "convention", "seq", "frame", "degrees", "normalize", "values"];
let convert = null;

function formState() {
  const s = {};
  for (const f of fields) {
    const el = document.getElementById(f);
    s[f] = el.type === "checkbox" ? el.checked : el.value;
  }
  return s;
}

function setForm(state) {
  for (const f of fields) {
    if (!(f in state)) continue;
    const el = document.getElementById(f);
    if (el.type === "checkbox") el.checked = state[f] === true || state[f] === "1";
    else el.value = state[f];
  }
}

function fromFragment() {
  const params = new URLSearchParams(location.hash.slice(1));
  const s = {};
  for (const [k, v] of params) if (fields.includes(k)) s[k] = v;
  return s;
}

function toFragment(s) {
  const params = new URLSearchParams();
  for (const f of fields) params.set(f, typeof s[f] === "boolean" ? (s[f] ? "1" : "0") : s[f]);
  history.replaceState(null, "", "#" + params.toString());
}


function update() {
  if (!convert) return;
  const s = formState();
  toFragment(s);
  const request = {from: s.from, convention: s.convention, seq: s.seq, frame: s.frame, degrees: s.degrees,
                   normalize: s.normalize, values: s.values};
  const reply = JSON.parse(convert(JSON.stringify(request)));
  const error = document.getElementById("error-values");
  const values = document.getElementById("values");
  const body = document.querySelector("#outputs tbody");
  if (!reply.ok) {
    error.textContent = (reply.field === "values" ? "" : reply.field + ": ") + reply.error;
    values.classList.toggle("bad", reply.field === "values");
    body.replaceChildren();
    document.getElementById("picture").replaceChildren();
    document.getElementById("lock").hidden = true;
    return;
  }
  error.textContent = "";
  values.classList.remove("bad");
  const rows = [];
  for (const o of reply.outputs) {
    const tr = document.createElement("tr");
    tr.id = "out-" + o.id;
    const title = document.createElement("td");
    title.textContent = o.title;
    const vals = document.createElement("td");
    vals.className = "values";
    // String(v): the shortest text that reads back as the same double. An output the rotation has
    // none of (the Gibbs vector of a half turn) says why instead.
    vals.textContent = o.error ? "none: " + o.error : o.values.map(String).join(" ");
    vals.title = o.columns.join(" ");
    const words = document.createElement("td");
    words.className = "convention";
    words.textContent = o.convention + " [" + o.columns.join(" ") + "]";
    tr.append(title, vals, words);
    rows.push(tr);
  }
  body.replaceChildren(...rows);
  document.getElementById("lock").hidden = !reply.gimbal_lock;
  document.getElementById("picture").innerHTML = reply.svg.replace(/^<\?xml[^>]*>\s*/, "");
}

for (const f of fields) {
  const el = document.getElementById(f);
  el.addEventListener(el.type === "text" ? "input" : "change", update);
}

// Built with -sWASM_ASYNC_COMPILATION=0 the factory returns the ready module; a promise otherwise.
window.quatframeReady = Promise.resolve(QuatframeModule()).then((module) => {
  convert = module.cwrap("qf_convert", "string", ["string"]);
  setForm(fromFragment());
  document.getElementById("status").textContent = "ready";
  update();
});
window.addEventListener("hashchange", () => { setForm(fromFragment()); update(); });

"""Runs every command of docs/cookbook.md and compares what it prints with the text below it.

A ```console block holds commands, each on a line starting with "$ ", followed by exactly the
lines the command prints (standard output and standard error, in the order written). Commands run with sh in the
repository's root, with the tool's directory first on PATH.

    python3 cookbook.py QUATFRAME_BINARY REPOSITORY_ROOT
"""
import os
import subprocess
import sys

tool, root = sys.argv[1], sys.argv[2]
env = dict(os.environ, PATH=os.path.dirname(os.path.abspath(tool)) + os.pathsep + os.environ.get("PATH", ""))
lines = open(os.path.join(root, "docs", "cookbook.md"), encoding="utf-8").read().split("\n")

cases, in_block, current = [], False, None
for number, line in enumerate(lines, 1):
    if line.startswith("```"):
        in_block = line.strip() == "```console" if not in_block else False
        current = None
        continue
    if not in_block:
        continue
    if line.startswith("$ "):
        current = {"line": number, "command": line[2:], "want": []}
        cases.append(current)
    elif current is not None:
        current["want"].append(line)

passed = failed = 0
for c in cases:
    r = subprocess.run(["sh", "-c", c["command"]], cwd=root, env=env, stdout=subprocess.PIPE,
                       stderr=subprocess.STDOUT, text=True)
    got = r.stdout.rstrip("\n").split("\n") if r.stdout else []
    if got == c["want"]:
        passed += 1
    else:
        failed += 1
        print(f"docs/cookbook.md:{c['line']}: $ {c['command']}\n--- want\n" + "\n".join(c["want"]) +
              "\n--- got (exit " + str(r.returncode) + ")\n" + "\n".join(got))
if not cases:
    print("docs/cookbook.md: no commands found")
    failed += 1
print(f"{passed} passed, {failed} failed")
sys.exit(1 if failed else 0)

// The frames file loader: the shipped seed.toml, every rotation form, and each kind of bad file
// (the error must name the file, the line and the key).
#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <quatframe/frames_file.hpp>

#include "test_helpers.hpp"

namespace {

using quatframe::ErrorCode;
using quatframe::FrameFileError;
using Q = quatframe::Quaternion<double>;
using V = quatframe::Vector3<double>;
constexpr double eps = std::numeric_limits<double>::epsilon();
const double h = std::sqrt(0.5);

TEST(FramesFile, SeedFileGivesTheSeedsNumbers) {
  const auto g = quatframe::load_frames_file(QUATFRAME_EXAMPLES_DIR "/frames/seed.toml");
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("B", "A").rotation, Q(h, 0, 0, -h), 4 * eps));
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("C", "A").rotation, Q(h, 0, -h, 0), 4 * eps));
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("C", "B").rotation, Q(0.5, -0.5, -0.5, 0.5), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat(g.lookup("B", "A").apply_to_direction(V(1, 0, 0)), V(0, -1, 0), 4 * eps));
  EXPECT_EQ(g.frames().size(), 3u);
}

TEST(FramesFile, EveryRotationFormIsTheSame) {
  // C of the seed, five ways: axis/angle in degrees and radians, quaternion, matrix, Euler.
  const auto g = quatframe::parse_frames(R"(
[frames.A]
[frames.c_axis_deg]
parent = "A"
axis = [0, 1, 0]
angle_deg = 90
[frames.c_axis_rad]
parent = "A"
axis = [0, 1, 0]
angle_rad = 1.5707963267948966
[frames.c_quat]
parent = "A"
quat = [0.7071067811865476, 0, -0.7071067811865476, 0]
[frames.c_matrix]
parent = "A"
matrix = [[0, 0, -1], [0, 1, 0], [1, 0, 0]]
[frames.c_euler]
parent = "A"
euler = { seq = "zyx", kind = "intrinsic", angles_deg = [0, 90, 0] }
[frames.c_euler_ext]
parent = "A"
euler = { seq = "xyz", kind = "extrinsic", angles_rad = [0, 1.5707963267948966, 0] }
[frames.moved]
parent = "c_quat"
origin_in_parent = [1, 2, 3]
)");
  for (const char* name : {"c_axis_deg", "c_axis_rad", "c_quat", "c_matrix", "c_euler", "c_euler_ext"}) {
    EXPECT_TRUE(qf_test::same_rotation(g.lookup(name, "A").rotation, Q(h, 0, -h, 0), 4 * eps)) << name;
  }
  EXPECT_TRUE(qf_test::near_mat(g.lookup("c_quat", "moved").apply_to_point(V::Zero()), V(1, 2, 3), 0));
}

TEST(FramesFile, MovingFrame) {
  const auto g = quatframe::parse_frames(R"(
[frames.world]
[frames.robot]
parent = "world"
window = 10
[[frames.robot.samples]]
time = 0
origin_in_parent = [0, 0, 0]
[[frames.robot.samples]]
time = 2.0
axis = [0, 0, 1]
angle_deg = 90
origin_in_parent = [2, 0, 0]
)");
  const auto mid = g.lookup("world", "robot", 1.0);
  EXPECT_TRUE(qf_test::same_rotation(mid.rotation, Q(std::cos(M_PI / 8), 0, 0, std::sin(M_PI / 8)), 4 * eps));
  EXPECT_TRUE(qf_test::near_mat(mid.translation, V(1, 0, 0), 4 * eps));
  EXPECT_THROW((void)g.lookup("world", "robot", 3.0), quatframe::Error);
}

struct BadFile {
  const char* what;
  const char* text;
  ErrorCode code;
  std::size_t line;
  const char* key;
  const char* message_part;
};

const BadFile kBadFiles[] = {
    {"syntax", "[frames.A]\nparent = \n", ErrorCode::bad_file, 2, "", ""},
    {"not a table", "frames = 3\n", ErrorCode::bad_file, 1, "frames", "no [frames.NAME]"},
    {"no frames", "# nothing\n", ErrorCode::bad_file, 1, "frames", "no [frames.NAME]"},
    {"unknown top key", "[frames.A]\n[other]\nx = 1\n", ErrorCode::bad_file, 2, "other", "unknown key"},
    {"misspelt key", "[frames.A]\n[frames.B]\nparent = \"A\"\naxes = [0, 0, 1]\nangle_deg = 9\n", ErrorCode::bad_file,
     4, "frames.B.axes", "unknown key"},
    {"unknown parent", "[frames.A]\n[frames.B]\nparent = \"Z\"\n", ErrorCode::unknown_frame, 3, "frames.B.parent",
     "unknown frame 'Z'"},
    {"cycle", "[frames.A]\n[frames.B]\nparent = \"C\"\n[frames.C]\nparent = \"B\"\n", ErrorCode::cycle, 2,
     "frames.B.parent", "cycle: B -> C -> B"},
    {"self parent", "[frames.A]\nparent = \"A\"\n", ErrorCode::cycle, 1, "frames.A.parent", "cycle: A -> A"},
    {"defined twice", "[frames.A]\n[frames.B]\nparent = \"A\"\n[frames.B]\nparent = \"A\"\n", ErrorCode::bad_file, 4,
     "", ""},
    {"duplicate key", "[frames.A]\n[frames.B]\nparent = \"A\"\nparent = \"A\"\n", ErrorCode::bad_file, 4, "", ""},
    {"angle without axis", "[frames.A]\n[frames.B]\nparent = \"A\"\nangle_deg = 90\n", ErrorCode::bad_file, 4,
     "frames.B", "an angle needs an axis"},
    {"axis without angle", "[frames.A]\n[frames.B]\nparent = \"A\"\naxis = [0, 0, 1]\n", ErrorCode::bad_file, 4,
     "frames.B", "exactly one of angle_deg or angle_rad"},
    {"two rotations",
     "[frames.A]\n[frames.B]\nparent = \"A\"\nquat = [1, 0, 0, 0]\nmatrix = [[1,0,0],[0,1,0],[0,0,1]]\n",
     ErrorCode::bad_file, 2, "frames.B", "give one rotation"},
    {"zero axis", "[frames.A]\n[frames.B]\nparent = \"A\"\naxis = [0, 0, 0]\nangle_deg = 90\n", ErrorCode::zero_norm, 4,
     "frames.B.axis", "axis is (0, 0, 0)"},
    {"non-unit quaternion", "[frames.A]\n[frames.B]\nparent = \"A\"\nquat = [1, 1, 0, 0]\n", ErrorCode::not_unit, 4,
     "frames.B.quat", "norm is 1.4142135623730951"},
    {"the seed's printed matrix",
     "[frames.A]\n[frames.B]\nparent = \"A\"\nmatrix = [[0, 0, -1], [1, 0, 0], [0, 1, 0]]\n", ErrorCode::reflection, 4,
     "frames.B.matrix", "determinant -1"},
    {"wrong count", "[frames.A]\n[frames.B]\nparent = \"A\"\nquat = [1, 0, 0]\n", ErrorCode::bad_file, 4,
     "frames.B.quat", "must have 4 numbers, has 3"},
    {"not a number", "[frames.A]\n[frames.B]\nparent = \"A\"\norigin_in_parent = [1, \"two\", 3]\n",
     ErrorCode::bad_file, 4, "frames.B.origin_in_parent[1]", "must be a number"},
    {"huge number", "[frames.A]\n[frames.B]\nparent = \"A\"\norigin_in_parent = [1, 1e999, 3]\n", ErrorCode::bad_file,
     4, "", "'1e999' could not be interpreted"},
    {"nan", "[frames.A]\n[frames.B]\nparent = \"A\"\norigin_in_parent = [1, nan, 3]\n", ErrorCode::non_finite, 4,
     "frames.B.origin_in_parent[1]", "must be finite"},
    {"inf angle", "[frames.A]\n[frames.B]\nparent = \"A\"\naxis = [1, 0, 0]\nangle_deg = inf\n", ErrorCode::non_finite,
     5, "frames.B.angle_deg", "must be finite"},
    {"unknown sequence",
     "[frames.A]\n[frames.B]\nparent = \"A\"\neuler = { seq = \"zzy\", kind = \"intrinsic\", angles_deg = [0, 0, 0] "
     "}\n",
     ErrorCode::unknown_sequence, 4, "frames.B.euler.seq", "unknown Euler sequence 'zzy'"},
    {"euler kind missing",
     "[frames.A]\n[frames.B]\nparent = \"A\"\neuler = { seq = \"zyx\", angles_deg = [0, 0, 0] }\n", ErrorCode::bad_file,
     4, "frames.B.euler.kind", "\"intrinsic\" or \"extrinsic\""},
    {"parent not a string", "[frames.A]\n[frames.B]\nparent = 7\n", ErrorCode::bad_file, 3, "frames.B.parent",
     "must be a string"},
    {"sample without time",
     "[frames.A]\n[frames.B]\nparent = \"A\"\nwindow = 1\n[[frames.B.samples]]\nquat = [1,0,0,0]\n",
     ErrorCode::bad_file, 5, "frames.B.samples[0].time", "missing"},
    {"bad window", "[frames.A]\n[frames.B]\nparent = \"A\"\nwindow = -1\n[[frames.B.samples]]\ntime = 0\n",
     ErrorCode::bad_file, 4, "frames.B.window", "positive"},
    {"tf1's leading slash", "[frames.world]\n[frames.\"/base\"]\nparent = \"world\"\n", ErrorCode::bad_frame_name, 2,
     "frames./base", "frame name '/base' starts with '/': tf2 refuses it too (tf1's namespace prefix); write 'base'"},
};

TEST(FramesFile, EachKindOfBadFile) {
  for (const BadFile& bad : kBadFiles) {
    try {
      (void)quatframe::parse_frames(bad.text, "bad.toml");
      ADD_FAILURE() << bad.what << ": accepted";
    } catch (const FrameFileError& e) {
      EXPECT_EQ(e.code(), bad.code) << bad.what << ": " << e.what();
      EXPECT_EQ(e.file(), "bad.toml") << bad.what;
      EXPECT_EQ(e.line(), bad.line) << bad.what << ": " << e.what();
      if (*bad.key != '\0') {
        EXPECT_EQ(e.key(), bad.key) << bad.what << ": " << e.what();
      }
      EXPECT_NE(std::string(e.what()).find(bad.message_part), std::string::npos) << bad.what << ": " << e.what();
      EXPECT_EQ(std::string(e.what()).rfind("bad.toml:" + std::to_string(bad.line) + ": ", 0), 0u) << e.what();
    }
  }
}

TEST(FramesFile, HostileInputs) {
  // Deep nesting is refused by the parser, not by a crash.
  std::string deep = "[frames.A]\n[frames.B]\nparent = \"A\"\nquat = ";
  for (int i = 0; i < 100000; ++i) deep += "[";
  EXPECT_THROW((void)quatframe::parse_frames(deep), FrameFileError);
  // Many frames in a long chain load and answer.
  std::string chain = "[frames.f0]\n";
  for (int i = 1; i < 2000; ++i) {
    chain += "[frames.f" + std::to_string(i) + "]\nparent = \"f" + std::to_string(i - 1) +
             "\"\naxis = [0, 0, 1]\nangle_deg = 0.09\n";
  }
  const auto g = quatframe::parse_frames(chain);
  EXPECT_NEAR(quatframe::angular_distance(g.lookup("f1999", "f0").rotation, Q()), 1999 * 0.09 * M_PI / 180, 1e-10);
  // A missing file says so.
  try {
    (void)quatframe::load_frames_file("/nonexistent/frames.toml");
    FAIL();
  } catch (const FrameFileError& e) {
    EXPECT_STREQ(e.what(), "/nonexistent/frames.toml:0: cannot open the file");
  }
}

// ---------------------------------------------------------------- issue 26: bounded on any input

namespace issue26 {

/// The FrameFileError that parsing `text` throws (a test failure when it loads).
FrameFileError error_of(const std::string& text) {
  try {
    (void)quatframe::parse_frames(text, "big.toml");
  } catch (const FrameFileError& e) {
    return e;
  }
  ADD_FAILURE() << "loaded";
  return FrameFileError(ErrorCode::bad_file, "", 0, "", "(loaded)");
}

TEST(FramesFile, DottedKeyDepthIsRefusedBeforeTheParser) {
  // 100 000 dotted parts overflowed the stack inside toml++.
  std::string header = "[frames.A]\n[frames.B]\nparent = \"A\"\n[x";
  for (int i = 0; i < 100000; ++i) header += ".x";
  header += "]\n";
  FrameFileError e = error_of(header);
  EXPECT_EQ(e.code(), ErrorCode::bad_file);
  EXPECT_EQ(e.line(), 4u) << e.what();
  EXPECT_NE(std::string(e.what()).find("nested deeper than 128 levels"), std::string::npos) << e.what();
  // The same as a dotted key, and as inline tables and arrays, each on its line.
  std::string key = "[frames.A]\n";
  for (int i = 0; i < 100000; ++i) key += "x.";
  e = error_of(key + "x = 1\n");
  EXPECT_EQ(e.line(), 2u) << e.what();
  EXPECT_NE(std::string(e.what()).find("nested deeper than 128 levels"), std::string::npos) << e.what();
  std::string inline_tables = "[frames.A]\n\n[frames.B]\nparent = \"A\"\nw = ";
  for (int i = 0; i < 100000; ++i) inline_tables += "{a = ";
  e = error_of(inline_tables);
  EXPECT_EQ(e.line(), 5u) << e.what();
  std::string arrays = "[frames.A]\nq = [\n";
  for (int i = 0; i < 100000; ++i) arrays += "[";
  e = error_of(arrays);
  EXPECT_EQ(e.line(), 3u) << e.what();
  // Dots and brackets inside strings and comments are no nesting: 200 of each load.
  std::string quoted = "# [[[[ a.b.c.d {{{{\n[frames.\"";
  for (int i = 0; i < 200; ++i) quoted += "a.[{";
  quoted += "\"]\n[frames.B]\nparent = '''x.y.z'''\n";
  e = error_of(quoted);
  EXPECT_EQ(e.code(), ErrorCode::unknown_frame) << e.what();  // the parser saw the file: parent 'x.y.z' unknown
  // At the limit the parser reads it (128 levels: two for [frames.A], one for the key, 125
  // arrays), one more is refused.
  const auto nested = [](int levels) {
    return "[frames.A]\nparent_list = " + std::string(static_cast<std::size_t>(levels), '[') +
           std::string(static_cast<std::size_t>(levels), ']') + "\n";
  };
  e = error_of(nested(125));
  EXPECT_EQ(e.key(), "frames.A.parent_list") << e.what();  // past the limit check: an unknown key
  e = error_of(nested(126));
  EXPECT_EQ(e.line(), 2u) << e.what();
  EXPECT_NE(std::string(e.what()).find("nested deeper than 128 levels"), std::string::npos) << e.what();
}

std::string chain_file(int n) {
  std::string text = "[frames.f0]\n";
  for (int i = 1; i < n; ++i)
    text += "[frames.f" + std::to_string(i) + "]\nparent = \"f" + std::to_string(i - 1) + "\"\n";
  return text;
}

TEST(FramesFile, DeepParentChainLoadsWithoutRecursion) {
  // 17 000 levels overflowed add_with_parents' recursion after copying the chain at each level.
  const int n = 30000;
  const auto g = quatframe::parse_frames(chain_file(n));
  const auto frames = g.frames();
  ASSERT_EQ(frames.size(), static_cast<std::size_t>(n));
  EXPECT_EQ(frames.back().depth, n - 1);
  EXPECT_EQ(frames.back().name, "f" + std::to_string(n - 1));
  EXPECT_TRUE(qf_test::same_rotation(g.lookup("f0", "f29999").rotation, Q(), 0));
  // A long cycle is found and named without listing every frame on it.
  std::string cycle = chain_file(n);
  cycle.replace(0, std::string("[frames.f0]\n").size(), "[frames.f0]\nparent = \"f" + std::to_string(n - 1) + "\"\n");
  const FrameFileError e = error_of(cycle);
  EXPECT_EQ(e.code(), ErrorCode::cycle) << e.what();
  EXPECT_LT(std::string(e.what()).size(), 400u) << e.what();
  EXPECT_NE(std::string(e.what()).find("(30000 frames)"), std::string::npos) << e.what();
}

TEST(FramesFile, ShuffledSamplesAreSortedAndADuplicateTimeNamesBothLines) {
  // Samples in any order give the same frame; two samples at one time are an error (they
  // silently replaced each other).
  std::vector<int> times(2000);
  for (int i = 0; i < 2000; ++i) times[i] = i;
  std::mt19937 rng(26);
  std::shuffle(times.begin(), times.end(), rng);
  std::string text = "[frames.world]\n[frames.robot]\nparent = \"world\"\n";
  for (int t : times) {
    text += "[[frames.robot.samples]]\ntime = " + std::to_string(t) + "\norigin_in_parent = [" + std::to_string(2 * t) +
            ", 0, 0]\n";
  }
  const auto g = quatframe::parse_frames(text);
  EXPECT_EQ(g.sample_count("robot"), 2000u);
  EXPECT_EQ(g.time_range("robot"), std::make_pair(0.0, 1999.0));
  EXPECT_EQ(g.lookup("world", "robot", 1234.5).translation.x(), 2469.0);
  // The duplicate: lines 4–6 hold time 3, lines 10–12 time 3 again.
  const FrameFileError e = error_of(
      "[frames.world]\n[frames.robot]\nparent = \"world\"\n[[frames.robot.samples]]\ntime = 3\n"
      "origin_in_parent = [1, 0, 0]\n[[frames.robot.samples]]\ntime = 1\n"
      "origin_in_parent = [2, 0, 0]\n[[frames.robot.samples]]\ntime = 3.0\norigin_in_parent = [3, 0, 0]\n");
  EXPECT_EQ(e.code(), ErrorCode::not_increasing) << e.what();
  EXPECT_EQ(e.line(), 11u) << e.what();
  EXPECT_EQ(e.key(), "frames.robot.samples[2].time") << e.what();
  EXPECT_STREQ(e.what(),
               "big.toml:11: frames.robot.samples[2].time: time 3 is given twice, on lines 5 and 11 (samples[0] and "
               "samples[2]): each sample needs its own time");
}

}  // namespace issue26

}  // namespace

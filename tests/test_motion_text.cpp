// The seed's text format: every malformed kind of input has its own exact message; writing then
// reading is bit-identical; writes are atomic and refuse non-finite values.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

#include "mmmsim/core/error.hpp"
#include "mmmsim/core/motion_text.hpp"

using namespace mmmsim;
namespace fs = std::filesystem;

namespace {

// A 2-DoF layout keeps the hand-written inputs short: frames of 3 numbers.
LayoutPtr tiny() { return hingeLayout("tiny", {"a", "b"}, {JointKind::Rotation, JointKind::Rotation}); }

std::string errorOf(const std::string& text, const LayoutPtr& layout = tiny()) {
  try {
    parseMotionText(text, layout, "m.txt");
  } catch (const InputError& e) {
    return e.what();
  }
  return "no error";
}

}  // namespace

TEST(MotionText, ReadsFramesIgnoringLineStructure) {
  const Motion m = parseMotionText("0.1 0.2 0\n0.3\n0.4 10 0.5 0.6\t20\r\n", tiny(), "m.txt");
  ASSERT_EQ(m.frameCount(), 3);
  EXPECT_EQ(m.frames(1, 0), 0.3);
  EXPECT_EQ(m.frames(2, 1), 0.6);
  EXPECT_EQ(m.timestamps_ms[2], 20.0);
}

TEST(MotionText, AcceptsExponentsAndSigns) {
  const Motion m = parseMotionText("-1e-3 +2.5E2 0", tiny(), "m.txt");
  EXPECT_EQ(m.frames(0, 0), -1e-3);
  EXPECT_EQ(m.frames(0, 1), 250.0);
}

TEST(MotionText, NonNumericToken) {
  EXPECT_EQ(errorOf("0 0 0\n0 abc 1\n"), "m.txt:2:3: expected a number, found 'abc'");
}

TEST(MotionText, TrailingGarbageInNumber) {
  EXPECT_EQ(errorOf("0 0.5x 0\n"), "m.txt:1:3: expected a number, found '0.5x'");
}

TEST(MotionText, NaN) {
  EXPECT_EQ(errorOf("0 0 0\n0 nan 1\n"), "m.txt:2:3: non-finite value 'nan' (NaN and Inf are not allowed)");
}

TEST(MotionText, Infinity) {
  EXPECT_EQ(errorOf("  -inf 0 0\n"), "m.txt:1:3: non-finite value '-inf' (NaN and Inf are not allowed)");
}

TEST(MotionText, OutOfRange) {
  EXPECT_EQ(errorOf("1e999 0 0"), "m.txt:1:1: number out of range: '1e999'");
}

TEST(MotionText, IncompleteLastFrame) {
  EXPECT_EQ(errorOf("0 0 0\n1 1 10\n2 2\n"),
            "m.txt:3:1: incomplete frame: 2 complete frames of 3 numbers (2 values + timestamp, layout tiny) read, 2 numbers left over");
}

TEST(MotionText, WrongFrameWidthForTheLayout) {
  // A 53-number line read as HMC (15 per frame): 3 frames and 8 numbers left over.
  std::string line;
  for (int i = 0; i < 53; ++i) {
    if (i) line += " ";
    line += std::to_string(i);
  }
  EXPECT_EQ(errorOf(line + "\n", hmcLayout()),
            "m.txt:1:126: incomplete frame: 3 complete frames of 15 numbers (14 values + timestamp, layout hmc) read, 8 numbers left over");
}

TEST(MotionText, DecreasingTimestamp) {
  EXPECT_EQ(errorOf("0 0 10\n0 0 5\n"),
            "m.txt:2:5: timestamp 5 ms of frame 1 is not after 10 ms of frame 0 (timestamps must increase)");
}

TEST(MotionText, RepeatedTimestamp) {
  EXPECT_EQ(errorOf("0 0 10\n0 0 20\n0 0 20\n"),
            "m.txt:3:5: timestamp 20 ms of frame 2 is not after 20 ms of frame 1 (timestamps must increase)");
}

TEST(MotionText, EmptyFile) {
  EXPECT_EQ(errorOf(""), "m.txt: empty motion file: no numbers (expected frames of 3 numbers for layout tiny)");
  EXPECT_EQ(errorOf(" \n\t\n"), "m.txt: empty motion file: no numbers (expected frames of 3 numbers for layout tiny)");
}

TEST(MotionText, MissingFile) {
  try {
    readMotionText("/nonexistent/motion.txt", tiny());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()), "/nonexistent/motion.txt: cannot open: No such file or directory");
  }
}

TEST(MotionText, WriteThenReadIsBitIdenticalOnRandomMotions) {
  std::mt19937_64 rng(1);
  std::uniform_int_distribution<uint64_t> bits;
  std::uniform_real_distribution<double> angle(-10, 10);
  const fs::path path = fs::temp_directory_path() / "mmmsim_roundtrip.txt";
  for (int trial = 0; trial < 20; ++trial) {
    Motion m(mmmLayout(), 50);
    for (int f = 0; f < m.frameCount(); ++f) {
      m.timestamps_ms[f] = f * 10.0 + angle(rng) * 1e-3 + 0.5;
      for (int i = 0; i < m.dof(); ++i) {
        double v;
        do {  // any finite double, including subnormals and huge values
          const uint64_t b = bits(rng);
          std::memcpy(&v, &b, sizeof v);
        } while (!std::isfinite(v));
        m.frames(f, i) = (i % 3 == 0) ? v : angle(rng);
      }
    }
    writeMotionText(path, m);
    const Motion r = readMotionText(path, mmmLayout());
    ASSERT_EQ(r.frameCount(), m.frameCount());
    EXPECT_EQ(std::memcmp(r.frames.data(), m.frames.data(), sizeof(double) * m.frames.size()), 0);
    EXPECT_EQ(r.timestamps_ms, m.timestamps_ms);
  }
  fs::remove(path);
}

TEST(MotionText, WriterRefusesNonFiniteAndLeavesTargetUntouched) {
  const fs::path dir = fs::temp_directory_path() / "mmmsim_atomic";
  fs::create_directories(dir);
  const fs::path path = dir / "out.txt";
  { std::ofstream(path) << "previous"; }
  Motion m(tiny(), 2);
  m.timestamps_ms = {0, 10};
  m.frames(1, 1) = std::nan("");
  EXPECT_THROW(writeMotionText(path, m), InputError);
  std::ifstream in(path);
  std::string content;
  std::getline(in, content);
  EXPECT_EQ(content, "previous");
  // No temporary file is left behind.
  int files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  EXPECT_EQ(files, 1);
  fs::remove_all(dir);
}

// The reader on hostile input: limits checked before the work they bound,
// I/O failures told apart, and every message one bounded line.
#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>

#include "mdp/json_io.hpp"
#include "mdp/validate.hpp"
#include "support/instances.hpp"
#include "support/read_error.hpp"

using namespace olc;
using olc::test::read_error;

namespace test_reader_limits {
namespace {

// One state "s", one action "a"; the fields given replace the defaults.
std::string one_state(const std::string& h = "1", const std::string& reward = "0", const std::string& extra = "") {
  return R"({"gamma": 0.5, "h": )" + h + R"(, "states": ["s"], "actions": ["a"],
    "transitions": {"s": {"a": {"s": 1}}}, "rewards": {"s": {"a": )" +
         reward + "}}" + extra + R"(,
    "data": {"components": [{"weight": 1, "start": {"s": 1}, "policy": {"s": {"a": 1}}}]}})";
}

std::string names(const std::string& prefix, int count) {
  std::string out = "[";
  for (int i = 0; i < count; ++i) out += (i ? ", \"" : "\"") + prefix + std::to_string(i) + "\"";
  return out + "]";
}

std::size_t count_of(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (auto pos = text.find(part); pos != std::string::npos; pos = text.find(part, pos + 1)) ++n;
  return n;
}

// The message olc_check would print is one bounded line.
void expect_one_line(const InputError& e) {
  const std::string line = e.path + ": " + e.what();
  EXPECT_EQ(line.find('\n'), std::string::npos) << line;
  EXPECT_EQ(line.find('\r'), std::string::npos) << line;
  EXPECT_LT(line.size(), 1000u) << line.substr(0, 2000);
}

template <class Error = InputError, class Read>
Error error_of(Read read) {
  try {
    read();
  } catch (const Error& e) {
    expect_one_line(e);
    return e;
  }
  ADD_FAILURE() << "no error thrown";
  return Error("", "");
}

bool contains(const std::exception& e, const std::string& part) {
  return std::string(e.what()).find(part) != std::string::npos;
}

std::filesystem::path temp_file(const std::string& name, const std::string& text) {
  auto path = std::filesystem::temp_directory_path() / ("olc_reader_" + std::to_string(::getpid()) + "_" + name);
  std::ofstream(path) << text;
  return path;
}

}  // namespace

// a. Limits, checked before the work.

TEST(ReaderLimits, EndlessInputStopsAtTheSizeLimit) {
  auto start = std::chrono::steady_clock::now();
  auto e = error_of([] { read_instance_file("/dev/zero"); });  // the default limit
  EXPECT_TRUE(contains(e, "input larger than 67108864 bytes")) << e.what();
  EXPECT_EQ(e.path, "$");
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(10));
  ReadOptions small;
  small.max_input_bytes = 100;
  const std::string text = one_state();
  ASSERT_GT(text.size(), 100u);
  EXPECT_TRUE(contains(read_error(text, small), "input larger than 100 bytes"));
  auto file = temp_file("big.json", text);  // a regular file: refused by its size
  EXPECT_TRUE(contains(error_of([&] { read_instance_file(file.string(), small); }), "input larger than 100 bytes"));
  std::istringstream stream(text);
  EXPECT_TRUE(contains(error_of([&] { read_instance(stream, small); }), "input larger than 100 bytes"));
  small.max_input_bytes = text.size();  // exactly at the limit is fine
  EXPECT_NO_THROW(read_instance_string(text, small));
  std::filesystem::remove(file);
}

TEST(ReaderLimits, NestingDeeperThanTheLimitIsRefusedWithItsPath) {
  // 200 000 unclosed arrays under "format": no recursion, no deep DOM.
  auto e = read_error(R"({"format": )" + std::string(200000, '['));
  EXPECT_TRUE(contains(e, "nested deeper than 64 levels")) << e.what();
  EXPECT_TRUE(contains(e, "--max-depth")) << e.what();
  EXPECT_EQ(e.path.rfind("format[0][0]", 0), 0u) << e.path;
  // Within the limit, a nested value is described in a few words.
  e = read_error(R"({"format": )" + std::string(60, '[') + "1" + std::string(60, ']') + "}");
  EXPECT_TRUE(contains(e, "unknown format an array of 1 element")) << e.what();
  ReadOptions shallow;
  shallow.max_depth = 5;
  e = read_error(test::fork_mdp(test::fork_components), shallow);
  EXPECT_TRUE(contains(e, "nested deeper than 5 levels")) << e.what();
  EXPECT_EQ(e.path, "data.components[0].policy.A");
}

TEST(ReaderLimits, HugeNumbersAreRefusedBeforeTheyAreBuilt) {
  auto e = read_error(one_state("1", "1e999999"));
  EXPECT_EQ(e.path, "rewards.s.a");
  EXPECT_TRUE(contains(e, "exponent beyond +-1000")) << e.what();
  EXPECT_TRUE(contains(e, "--max-exponent")) << e.what();
  EXPECT_EQ(read_error(one_state("1", "\"-3e-1001\"")).path, "rewards.s.a");
  ReadOptions wide;
  wide.max_exponent = 1000000;
  EXPECT_EQ(read_instance_string(one_state("1", "1e999999"), wide).mdp.reward(0, 0),
            Rational(boost::multiprecision::pow(boost::multiprecision::mpz_int(10), 999999)));
  // Bare literals beyond a double are read exactly too, not as overflows.
  EXPECT_EQ(read_instance_string(one_state("1", "-1e400")).mdp.reward(0, 0),
            -Rational(boost::multiprecision::pow(boost::multiprecision::mpz_int(10), 400)));
  EXPECT_EQ(read_instance_string(one_state("1", "123456789012345678901234567890")).mdp.reward(0, 0),
            Rational(boost::multiprecision::mpz_int("123456789012345678901234567890")));
  EXPECT_TRUE(contains(read_error(R"({"gamma": 1.5e3,,})"), "line 1, column 17"));
  // Thousands of such numbers: refused at the first, at once (each would cost ~60 ms).
  std::string rewards, transitions;
  for (int i = 0; i < 2500; ++i) {
    std::string s = "\"s" + std::to_string(i) + "\"";
    transitions += (i ? ", " : "") + s + R"(: {"a": {"s0": 1}})";
    rewards += (i ? ", " : "") + s + R"(: {"a": 1e999999})";
  }
  std::string text = R"({"gamma": 0.5, "h": 1, "states": )" + names("s", 2500) +
                     R"(, "actions": ["a"], "transitions": {)" + transitions + "}, \"rewards\": {" + rewards + "}}";
  auto start = std::chrono::steady_clock::now();
  e = read_error(text);
  EXPECT_LT(std::chrono::steady_clock::now() - start, std::chrono::seconds(5));
  EXPECT_TRUE(contains(e, "exponent")) << e.what();
  // Digits: each integer of p/q is counted, and the message shows the ends only.
  e = read_error(one_state("1", "\"1/" + std::string(5000, '7') + "\""));
  EXPECT_TRUE(contains(e, "more than 1000 digits")) << e.what();
  EXPECT_TRUE(contains(e, "(5002 characters)")) << e.what();
  EXPECT_NO_THROW(
      read_instance_string(one_state("1", "\"" + std::string(1000, '7') + "/" + std::string(1000, '3') + "\"")));
}

TEST(ReaderLimits, ChunkLengthsAreWholeNumbersWithinTheLimit) {
  auto e = read_error(one_state("18446744073709551615"));
  EXPECT_EQ(e.path, "h");
  EXPECT_TRUE(contains(e, "h = 18446744073709551615 is above 10000 (raise the limit with --max-h)")) << e.what();
  EXPECT_FALSE(contains(e, "-1")) << e.what();
  EXPECT_EQ(read_instance_string(one_state("2.0")).h, 2);  // a whole number written as a decimal
  EXPECT_EQ(read_instance_string(one_state("3e0")).h, 3);
  e = read_error(one_state("1.5"));
  EXPECT_TRUE(contains(e, "expected a whole number, got the number 1.5")) << e.what();
  EXPECT_FALSE(contains(e, "\"1.5\"")) << e.what();
  EXPECT_TRUE(contains(read_error(one_state("\"2\"")), "got the string \"2\""));
  EXPECT_TRUE(contains(read_error(one_state("-4")), "at least 1, got -4"));
  EXPECT_EQ(read_error(one_state("10001")).path, "h");
  ReadOptions longer;
  longer.max_h = 20000;
  EXPECT_EQ(read_instance_string(one_state("10001"), longer).h, 10001);
  e = read_error(one_state("1", "0", R"(, "n": 100000)"));
  EXPECT_EQ(e.path, "n");
  EXPECT_TRUE(contains(e, "--max-n")) << e.what();
}

TEST(ReaderLimits, DeclaredTableSizesAreCheckedBeforeAllocation) {
  // A dense 20000 x 20000 state-action table (4 * 10^8 rows of T and r).
  auto e = read_error(R"({"gamma": 0.5, "h": 1, "states": )" + names("s", 20000) + R"(, "actions": )" +
                      names("a", 20000) + R"(, "transitions": {}, "data": {}})");
  EXPECT_EQ(e.path, "actions");
  EXPECT_TRUE(contains(e, "400000000 state-action pairs, more than 4000000")) << e.what();
  ReadOptions few;
  few.max_states = 2;
  e = read_error(test::fork_mdp(test::fork_components), few);
  EXPECT_EQ(e.path, "states");
  EXPECT_TRUE(contains(e, "3 names, more than 2 (raise the limit with --max-states)")) << e.what();
  few = {};
  few.max_actions = 1;
  EXPECT_EQ(read_error(test::fork_mdp(test::fork_components), few).path, "actions");
  few = {};
  few.max_transitions = 3;  // A's rows hold 2 + 2 entries
  e = read_error(test::fork_mdp(test::fork_components), few);
  EXPECT_EQ(e.path, "transitions.A.v");
  EXPECT_TRUE(contains(e, "--max-transitions")) << e.what();
}

TEST(ReaderLimits, DataTablesAreCountedAgainstTheLimit) {
  // One episode of 1000 steps with h = 50: 951 windows of 101 entries each.
  std::string states = "[", actions = "[";
  for (int i = 0; i < 1000; ++i) states += "\"s\", ", actions += std::string(i ? ", " : "") + "\"a\"";
  std::string text = R"({"gamma": 0.5, "h": 50, "states": ["s"], "actions": ["a"],
    "transitions": {"s": {"a": {"s": 1}}}, "data": {"episodes": [{"states": )" +
                     states + "\"s\"], \"actions\": " + actions + "]}]}}";
  ReadOptions small;
  small.max_data_entries = 50000;
  auto e = read_error(text, small);
  EXPECT_EQ(e.path, "data.episodes[0]");
  EXPECT_TRUE(contains(e, "951 windows")) << e.what();
  EXPECT_TRUE(contains(e, "--max-data-entries")) << e.what();
  small.max_data_entries = 951 * 101;
  EXPECT_NO_THROW(read_instance_string(text, small));
  // Each step of "policy_steps" is a table over every state.
  std::string steps;
  for (int i = 0; i < 20; ++i) steps += std::string(i ? ", " : "") + R"({"s0": {"a": 1}})";
  text = R"({"gamma": 0.5, "h": 1, "states": )" + names("s", 1000) + R"(, "actions": ["a"], "transitions": {)";
  for (int i = 0; i < 1000; ++i) text += (i ? ", \"s" : "\"s") + std::to_string(i) + R"(": {"a": {"s0": 1}})";
  text += R"(}, "data": {"components": [{"weight": 1, "start": {"s0": 1}, "policy_steps": [)" + steps + "]}]}}";
  small.max_data_entries = 10000;
  EXPECT_EQ(read_error(text, small).path, "data.components[0].policy_steps[10]");
}

TEST(ReaderLimits, UnreadableInputsAreIoErrors) {
  const auto dir = std::filesystem::temp_directory_path();
  auto e = error_of<IoError>([&] { read_instance_file(dir.string()); });
  EXPECT_TRUE(contains(e, "is a directory")) << e.what();
  EXPECT_EQ(e.file, dir.string());
  e = error_of<IoError>([] { read_instance_file("/nonexistent/olc/input.json"); });
  EXPECT_TRUE(contains(e, "cannot open: No such file or directory")) << e.what();
  // A bad input is an InputError but not an IoError.
  try {
    read_instance_string("{");
    ADD_FAILURE() << "no error";
  } catch (const IoError&) {
    ADD_FAILURE() << "malformed JSON reported as an I/O error";
  } catch (const InputError&) {
  }
}

// b. Messages: one line, values shortened, each fact once.

TEST(ReaderMessages, NamesWithControlCharactersStayOnOneLine) {
  std::string text = one_state();
  text.replace(text.find(R"("transitions": {"s")"), 19, R"("transitions": {"x\ny\u0007")");
  auto e = read_error(text);
  EXPECT_EQ(e.path, "transitions.x\\ny\\x07");
  EXPECT_TRUE(contains(e, "unknown state 'x\\ny\\x07'")) << e.what();
  // The safety net: any InputError, whoever throws it, is one line.
  InputError direct("a\nb", "c\r\nd");
  EXPECT_EQ(direct.path, "a\\nb");
  EXPECT_STREQ(direct.what(), "c\\r\\nd");
}

TEST(ReaderMessages, LongValuesAreShownByTheirEndsAndLength) {
  std::string text = one_state();
  const std::string name(1000000, 'z');
  text.replace(text.find(R"("start": {"s")"), 13, R"("start": {")" + name + "\"");
  auto e = read_error(text);
  EXPECT_TRUE(contains(e, "unknown state 'zzzzzzzzzzzzzzzzzzzzzzzzzzzzzz...zzzzzzzzzz (1000000 characters)'"))
      << e.what();
  EXPECT_LT(e.path.size(), 200u);
  ReadOptions wide;
  wide.max_number_digits = 10000;
  text = one_state();
  text.replace(text.find("0.5"), 3, "\"1" + std::string(5000, '0') + "\"");
  e = read_error(text, wide);
  EXPECT_EQ(e.path, "gamma");
  EXPECT_TRUE(contains(e, "got 100000000000000000000000000000...0000000000 (5001 characters)")) << e.what();
}

TEST(ReaderMessages, MalformedJsonSaysItsPositionOnce) {
  auto e = read_error("{\n  \"gamma\": 0.5,\n  \"h\": }");
  EXPECT_TRUE(contains(e, "malformed JSON at line 3, column 8: ")) << e.what();
  EXPECT_EQ(count_of(e.what(), "line"), 1u) << e.what();
  EXPECT_EQ(count_of(e.what(), "column"), 1u) << e.what();
  // An unterminated 1 MB string: the parser's echo of it is shortened.
  e = read_error("{\"name\": \"" + std::string(1000000, 'q'));
  EXPECT_TRUE(contains(e, "malformed JSON at line 1")) << e.what();
  e = read_error(R"({"gamma": 0.5, "gamma": 0.6})");
  EXPECT_EQ(e.path, "gamma");
  EXPECT_TRUE(contains(e, "duplicate key \"gamma\"")) << e.what();
}

TEST(ReaderMessages, AnOpenSupportNamesAFewStates) {
  // s0 reaches s1..s20 in one step, none of which the data starts from.
  std::string next, transitions, segments;
  for (int i = 1; i <= 20; ++i) {
    std::string s = "\"s" + std::to_string(i) + "\"";
    next += (i > 1 ? ", " : "") + s + ": \"1/20\"";
    transitions += ", " + s + R"(: {"a": {"s0": 1}})";
    segments += std::string(i > 1 ? ", " : "") + R"({"states": ["s0", )" + s + R"(], "actions": ["a"]})";
  }
  auto instance = read_instance_string(R"({"gamma": 0.5, "h": 1, "states": )" + names("s", 21) +
                                       R"(, "actions": ["a"], "transitions": {"s0": {"a": {)" + next + "}}" +
                                       transitions + R"(}, "data": {"segments": [)" + segments + "]}}");
  auto e = error_of([&] { check_support_closed(instance.mdp, instance.data, 1); });
  EXPECT_TRUE(contains(e, "'s1' (reached from 's0')")) << e.what();
  EXPECT_TRUE(contains(e, " and 15 more")) << e.what();
}

}  // namespace test_reader_limits

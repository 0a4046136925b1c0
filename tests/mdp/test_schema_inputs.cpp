// The other half of the schema's agreement with olc_check: the reader itself
// rejects every file under bad_inputs/ where its description says ("bad:
// PATH: words"), and accepts every file under good_inputs/ and examples/.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "mdp/json_io.hpp"

using namespace olc;

namespace test_schema_inputs {
namespace {

std::vector<std::filesystem::path> json_files(const std::string& folder) {
  std::vector<std::filesystem::path> out;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(OLC_SOURCE_DIR) + "/" + folder))
    if (entry.path().extension() == ".json") out.push_back(entry.path());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

TEST(SchemaInputs, TheReaderRejectsEveryBadInputWhereItsDescriptionSays) {
  auto files = json_files("tests/mdp/bad_inputs");
  ASSERT_GE(files.size(), 20u);
  for (const auto& file : files) {
    std::ifstream in(file);
    std::string description = nlohmann::json::parse(in)["description"];
    ASSERT_EQ(description.rfind("bad: ", 0), 0u) << file;
    auto colon = description.find(": ", 5);
    std::string path = description.substr(5, colon - 5), words = description.substr(colon + 2);
    try {
      read_instance_file(file.string());
      ADD_FAILURE() << file << " was accepted";
    } catch (const InputError& e) {
      EXPECT_EQ(e.path, path) << file << ": " << e.what();
      EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << file << ": " << e.what();
    }
  }
}

TEST(SchemaInputs, TheReaderAcceptsEveryGoodInputAndExample) {
  auto files = json_files("tests/mdp/good_inputs");
  auto examples = json_files("examples");
  files.insert(files.end(), examples.begin(), examples.end());
  for (const auto& file : files) EXPECT_NO_THROW(read_instance_file(file.string())) << file;
}

}  // namespace test_schema_inputs

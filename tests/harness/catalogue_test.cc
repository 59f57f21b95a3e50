#include "trajbench/harness/catalogue.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "trajbench/harness/spec.h"

namespace trajbench {
namespace {

// Every registered entry, in registration order, with every option the entry describes.
template <typename Product>
void ExpectTheRegistry(const Registry<Product>& registry) {
  const nlohmann::json catalogue = CatalogueJson(registry);
  ASSERT_TRUE(catalogue.is_array());
  ASSERT_EQ(catalogue.size(), registry.entries().size());
  for (std::size_t i = 0; i < catalogue.size(); ++i) {
    const auto& entry = registry.entries()[i];
    EXPECT_EQ(catalogue[i]["name"], entry.name);
    EXPECT_EQ(catalogue[i]["description"], entry.description);
    const std::vector<OptionInfo> options = entry.describe_options();
    ASSERT_EQ(catalogue[i]["options"].size(), options.size()) << entry.name;
    for (std::size_t j = 0; j < options.size(); ++j) {
      const nlohmann::json& option = catalogue[i]["options"][j];
      EXPECT_EQ(option["name"], options[j].name);
      EXPECT_EQ(option["type"], options[j].type);
      EXPECT_EQ(option["rule"], options[j].rule);
      EXPECT_EQ(option["description"], options[j].description);
      EXPECT_TRUE(option.contains("default")) << entry.name << "." << options[j].name;
    }
  }
}

TEST(Catalogue, ListsEveryProblemAndAlgorithmWithItsOptions) {
  ExpectTheRegistry(Registries::Builtin().problems);
  ExpectTheRegistry(Registries::Builtin().algorithms);
}

const nlohmann::json& Option(const nlohmann::json& catalogue, const std::string& entry,
                             const std::string& option) {
  for (const auto& e : catalogue) {
    if (e["name"] != entry) continue;
    for (const auto& o : e["options"]) {
      if (o["name"] == option) return o;
    }
  }
  static const nlohmann::json none;
  ADD_FAILURE() << "no option " << entry << "." << option;
  return none;
}

// Defaults are typed as the entry resolves them; an option with no usable default (the
// external algorithm's command) keeps the text `trajbench list` prints.
TEST(Catalogue, DefaultsAreTheResolvedValues) {
  const nlohmann::json algorithms = CatalogueJson(Registries::Builtin().algorithms);
  EXPECT_EQ(Option(algorithms, "pso", "alpha")["default"], 0.7);
  EXPECT_EQ(Option(algorithms, "pso", "alpha")["type"], "real");
  EXPECT_EQ(Option(algorithms, "random", "batch")["default"], 100);
  EXPECT_EQ(Option(algorithms, "random", "batch")["rule"], "must be in [1, 1000000]");
  EXPECT_TRUE(Option(algorithms, "external", "command")["default"].is_string());
  const nlohmann::json problems = CatalogueJson(Registries::Builtin().problems);
  EXPECT_EQ(Option(problems, "sphere", "dimension")["default"], 6);
}

TEST(Catalogue, SpecFieldsAreTheParsersTables) {
  const nlohmann::json fields = SpecFieldsJson();
  ASSERT_EQ(fields["spec"].size(), SpecObjects().size());
  for (std::size_t i = 0; i < SpecObjects().size(); ++i) {
    const SpecObject& object = SpecObjects()[i];
    EXPECT_EQ(fields["spec"][i]["path"], object.path);
    ASSERT_EQ(fields["spec"][i]["fields"].size(), object.fields.size());
    for (std::size_t j = 0; j < object.fields.size(); ++j) {
      const nlohmann::json& field = fields["spec"][i]["fields"][j];
      EXPECT_EQ(field["name"], object.fields[j].name);
      EXPECT_EQ(field["default"], object.fields[j].fallback);
      EXPECT_EQ(field["rule"], object.fields[j].rule);
      EXPECT_EQ(field["meaning"], object.fields[j].meaning);
    }
  }
  EXPECT_EQ(fields["spec"][0]["fields"][2]["name"], "trials");
  EXPECT_EQ(fields["spec"][0]["fields"][2]["default"], "1");
  EXPECT_EQ(fields["suite"][0]["fields"][0]["name"], "suite");
}

}  // namespace
}  // namespace trajbench

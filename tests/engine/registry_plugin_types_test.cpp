// Registry::add_plugin_types on a registry of its own: a plugin's types are added all or
// none, with their origin; a name taken by a built-in type, by another plugin or twice by
// the same plugin refuses every one of them. And find_on_search_path's order.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "framework/engine/error.hpp"
#include "framework/engine/registry.hpp"
#include "framework/engine/search_path.hpp"
#include "tests/plugins/first_order_lag.hpp"

namespace flotilla::registry_plugin_types_test {
namespace {

using test_plugin::first_order_lag_type;

std::string message_of(Registry& registry, std::vector<BlockType> types, const std::string& file) {
  try {
    registry.add_plugin_types(std::move(types), file);
  } catch (const DiagramError& e) {
    return e.what();
  }
  return "";
}

TEST(RegistryPluginTypes, AreAddedWithTheirOrigin) {
  Registry registry;
  registry.add(first_order_lag_type("BuiltInLag"));
  registry.add_plugin_types({first_order_lag_type("A"), first_order_lag_type("B")}, "/p/liba.so");
  ASSERT_NE(registry.find("A"), nullptr);
  ASSERT_NE(registry.find("B"), nullptr);
  EXPECT_EQ(registry.origin("A"), "/p/liba.so");
  EXPECT_EQ(registry.origin("BuiltInLag"), "");
  EXPECT_EQ(registry.origin("Unknown"), "");
  EXPECT_EQ(registry.all().size(), 3u);
  // The factory is the plugin's: it makes the block and checks its parameters.
  const auto block = registry.make("A", Params(Json{{"time_constant", 2.0}, {"width", 3}}));
  EXPECT_EQ(block->continuous_state_size(), 3);
}

TEST(RegistryPluginTypes, AClashRefusesAllOfThePluginsTypes) {
  Registry registry;
  registry.add(first_order_lag_type("BuiltInLag"));
  registry.add_plugin_types({first_order_lag_type("A")}, "/p/liba.so");
  const std::string builtin = message_of(
      registry, {first_order_lag_type("C"), first_order_lag_type("BuiltInLag")}, "/p/libc.so");
  EXPECT_NE(
      builtin.find("plugin '/p/libc.so' registers block type 'BuiltInLag', which is built in"),
      std::string::npos)
      << builtin;
  const std::string other =
      message_of(registry, {first_order_lag_type("D"), first_order_lag_type("A")}, "/p/libd.so");
  EXPECT_NE(other.find("'A', which plugin '/p/liba.so' registered already"), std::string::npos)
      << other;
  const std::string twice =
      message_of(registry, {first_order_lag_type("E"), first_order_lag_type("E")}, "/p/libe.so");
  EXPECT_NE(twice.find("registers block type 'E' twice"), std::string::npos) << twice;
  BlockType no_factory = first_order_lag_type("F");
  no_factory.make = nullptr;
  EXPECT_NE(message_of(registry, {no_factory}, "/p/libf.so").find("'F' without a factory"),
            std::string::npos);
  EXPECT_NE(message_of(registry, {first_order_lag_type("")}, "/p/libg.so").find("empty name"),
            std::string::npos);
  // None of the refused plugins' types is there.
  for (const char* name : {"C", "D", "E", "F"}) EXPECT_EQ(registry.find(name), nullptr) << name;
  EXPECT_EQ(registry.all().size(), 2u);
}

TEST(RegistryPluginTypes, CapturedRegistrationsAreNotAdded) {
  Registry registry;
  std::vector<BlockType> captured;
  registry.capture_registrations(&captured);
  registry.add(first_order_lag_type("Captured"));
  registry.capture_registrations(nullptr);
  ASSERT_EQ(captured.size(), 1u);
  EXPECT_EQ(captured[0].name, "Captured");
  EXPECT_EQ(registry.find("Captured"), nullptr);
}

TEST(SearchPathFolders, LooksNextToTheFileFirstThenInTheVariablesFoldersInOrder) {
  namespace fs = std::filesystem;
  const fs::path root =
      fs::temp_directory_path() / ("flotilla_search_" + std::to_string(::getpid()));
  for (const char* folder : {"here", "first", "second"}) fs::create_directories(root / folder);
  std::ofstream(root / "second" / "a.json") << "{}";
  std::ofstream(root / "first" / "b.json") << "{}";
  std::ofstream(root / "second" / "b.json") << "{}";
  std::ofstream(root / "here" / "c.json") << "{}";
  std::ofstream(root / "first" / "c.json") << "{}";
  const std::string variable = "FLOTILLA_TEST_SEARCH_PATH";
  ::setenv(variable.c_str(),
           ((root / "first").string() + "::" + (root / "second").string()).c_str(), 1);
  const std::string here = (root / "here").string();
  EXPECT_EQ(search_path_folders(variable.c_str()),
            (std::vector<std::string>{(root / "first").string(), (root / "second").string()}));
  EXPECT_EQ(find_on_search_path("a.json", here, variable.c_str()).path,
            (root / "second" / "a.json").string());
  EXPECT_EQ(find_on_search_path("b.json", here, variable.c_str()).path,
            (root / "first" / "b.json").string());
  EXPECT_EQ(find_on_search_path("c.json", here, variable.c_str()).path,
            (root / "here" / "c.json").string());
  const SearchResult missing = find_on_search_path("d.json", here, variable.c_str());
  EXPECT_FALSE(missing.found);
  EXPECT_EQ(missing.path, (root / "here" / "d.json").string());
  EXPECT_NE(missing.looked_in.find("then in FLOTILLA_TEST_SEARCH_PATH: "), std::string::npos);
  // An absolute name is never searched.
  EXPECT_FALSE(find_on_search_path((root / "a.json").string(), here, variable.c_str()).found);
  ::unsetenv(variable.c_str());
  EXPECT_TRUE(search_path_folders(variable.c_str()).empty());
  EXPECT_FALSE(find_on_search_path("a.json", here, variable.c_str()).found);
  fs::remove_all(root);
}

}  // namespace
}  // namespace flotilla::registry_plugin_types_test

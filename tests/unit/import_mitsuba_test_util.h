// Helpers for the Mitsuba 3 importer tests: scene files written to a temporary folder, the
// importer's document, and its error message.
#pragma once

#include <gtest/gtest.h>

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <string>

#include "candela/core/error.h"
#include "candela/scene/importers/mitsuba_importer.h"

namespace candela::test {

using Json = scene_json::Json;

// A fresh folder per test, removed at the end of the program.
inline std::filesystem::path mitsuba_temp_dir() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path dir =
      std::filesystem::temp_directory_path() /
      fmt::format("candela_mitsuba_{}_{}", info->test_suite_name(), info->name());
  std::filesystem::create_directories(dir);
  return dir;
}

inline std::string write_file(const std::string& name, const std::string& text) {
  const std::filesystem::path path = mitsuba_temp_dir() / name;
  std::ofstream(path, std::ios::binary) << text;
  return path.string();
}

// A sensor of 16 x 8 pixels at the origin looking down -z, fov 40 (x axis), 4 spp.
inline const char* kSensor = R"(
  <sensor type="perspective">
    <float name="fov" value="40"/>
    <transform name="to_world"><lookat origin="0, 0, 0" target="0, 0, -1" up="0, 1, 0"/></transform>
    <sampler type="independent"><integer name="sample_count" value="4"/></sampler>
    <film type="hdrfilm"><integer name="width" value="16"/><integer name="height" value="8"/></film>
  </sensor>
)";

// `body` inside <scene version="3.0.0"> with kSensor, written as scene.xml.
inline std::string scene_file(const std::string& body, const std::string& name = "scene.xml") {
  return write_file(name,
                    std::string("<scene version=\"3.0.0\">\n") + kSensor + body + "</scene>\n");
}

inline ImportedScene import_body(const std::string& body) {
  return import_mitsuba(scene_file(body));
}

// The one-line InputError of importing `path`, or a test failure.
inline std::string import_error(const std::string& path) {
  try {
    import_mitsuba(path);
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "importing " << path << " did not fail";
  return "";
}

inline ::testing::AssertionResult has_text(const std::string& text, const std::string& part) {
  if (text.find(part) != std::string::npos) return ::testing::AssertionSuccess();
  return ::testing::AssertionFailure() << "\n  text: " << text << "\n  lacks: " << part;
}

}  // namespace candela::test

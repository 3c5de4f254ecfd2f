// Bad pbrt-v4 files give one line "file:line: what was expected, found what".
#include <gtest/gtest.h>

#include "import_pbrt_test_util.h"

namespace candela {
namespace {

using test::import_error;
using test::pbrt_data;

void expect_error(const std::string& file, const std::string& expected_after_path) {
  const std::string path = pbrt_data(file);
  const std::string message = import_error(path);
  EXPECT_EQ(message, path + expected_after_path);
  EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
}

TEST(ImportPbrtErrors, UnterminatedString) {
  expect_error("bad_unterminated_string.pbrt",
               ":3: unterminated string: expected a closing '\"' on the same line");
}

TEST(ImportPbrtErrors, UnbalancedBracket) {
  expect_error("bad_unbalanced_bracket.pbrt",
               ":4: parameter \"point3 P\": unbalanced '[': expected ']', found 'Shape'");
  expect_error("bad_closing_bracket.pbrt", ":3: expected a directive, found ']' (unbalanced ']')");
}

TEST(ImportPbrtErrors, UnknownDirectiveListsTheKnownOnes) {
  const std::string path = pbrt_data("bad_unknown_directive.pbrt");
  const std::string message = import_error(path);
  EXPECT_EQ(message.rfind(path + ":3: unknown directive 'Sphere'; known: AttributeBegin, ", 0), 0u)
      << message;
  EXPECT_NE(message.find("Shape"), std::string::npos);
}

TEST(ImportPbrtErrors, MissingIncludeAndPlyFiles) {
  const std::string dir = std::string(CANDELA_SOURCE_DIR) + "/tests/data/import/pbrt/";
  expect_error(
      "bad_missing_include.pbrt",
      ":3: Include: file 'not_there.pbrt' not found (resolved to " + dir + "not_there.pbrt)");
  expect_error("bad_missing_ply.pbrt",
               ":3: Shape \"plymesh\" \"filename\": file 'meshes/missing.ply' not found "
               "(resolved to " +
                   dir + "meshes/missing.ply)");
}

TEST(ImportPbrtErrors, UnsupportedConstructs) {
  expect_error("bad_unsupported_shape.pbrt",
               ":3: Shape \"curve\": unsupported shape type; supported: trianglemesh, plymesh, "
               "bilinearmesh, sphere, disk");
  const std::string env = import_error(pbrt_data("bad_envmap.pbrt"));
  EXPECT_NE(env.find(":3: LightSource \"infinite\": \"filename\": pbrt-v4 environment images "
                     "use the equal-area octahedral mapping"),
            std::string::npos)
      << env;
}

TEST(ImportPbrtErrors, UnknownNamedMaterialAndBadNumbers) {
  const std::string a = test::write_pbrt(
      "bad_named.pbrt",
      "Camera \"perspective\"\nWorldBegin\nMakeNamedMaterial \"white\" \"string type\" "
      "\"diffuse\"\nNamedMaterial \"whte\"\n");
  EXPECT_EQ(import_error(a), a + ":4: NamedMaterial: unknown material 'whte'; defined: white");
  const std::string b = test::write_pbrt("bad_number.pbrt", "Translate 1 x 3\n");
  EXPECT_EQ(import_error(b), b + ":1: Translate: expected a number, found 'x'");
  const std::string c = test::write_pbrt("bad_material.pbrt", "WorldBegin\nMaterial \"plastic\"\n");
  EXPECT_EQ(import_error(c), c + ":2: Material \"plastic\": unsupported material type; "
                                 "supported: diffuse, coateddiffuse, conductor, coatedconductor, "
                                 "dielectric, thindielectric, diffusetransmission");
}

}  // namespace
}  // namespace candela

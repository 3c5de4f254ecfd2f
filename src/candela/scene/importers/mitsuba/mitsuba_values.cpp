// Numbers, transforms and named indices of refraction in Mitsuba 3 XML.
#include <fmt/format.h>

#include <cmath>
#include <cstdlib>

#include "candela/scene/importers/mitsuba/mitsuba_parts.h"
#include "candela/scene/transform.h"

namespace candela::mitsuba {

double parse_number(const Context& c, pugi::xml_node node, const std::string& text) {
  std::size_t start = text.find_first_not_of(" \t\r\n");
  std::size_t end = text.find_last_not_of(" \t\r\n");
  const std::string t = start == std::string::npos ? "" : text.substr(start, end - start + 1);
  char* stop = nullptr;
  const double v = std::strtod(t.c_str(), &stop);
  if (t.empty() || *stop != '\0' || !std::isfinite(v))
    c.fail(node, fmt::format("expected a number, found \"{}\"", text));
  return v;
}

// Values separated by commas and/or white space, as Mitsuba's string::tokenize reads them.
std::vector<double> parse_numbers(const Context& c, pugi::xml_node node, const std::string& text) {
  std::vector<double> values;
  std::string token;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char ch = i < text.size() ? text[i] : ' ';
    if (ch == ',' || ch == ' ' || ch == '\t' || ch == '\n' || ch == '\r') {
      if (!token.empty()) values.push_back(parse_number(c, node, token));
      token.clear();
    } else {
      token += ch;
    }
  }
  return values;
}

namespace {
Vec3 vector_attributes(const Context& c, pugi::xml_node n, double fallback) {
  if (const auto value = c.attribute(n, "value")) {
    if (n.attribute("x") || n.attribute("y") || n.attribute("z"))
      c.fail(n, "cannot mix \"value\" and \"x\"/\"y\"/\"z\" attributes");
    const std::vector<double> v = parse_numbers(c, n, *value);
    if (v.size() == 1) return Vec3(v[0]);
    if (v.size() != 3)
      c.fail(n, fmt::format("\"value\" must have 1 or 3 elements, found {}", v.size()));
    return Vec3(v[0], v[1], v[2]);
  }
  Vec3 v(fallback);
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (const auto a = c.attribute(n, axes[i])) v[i] = parse_number(c, n, *a);
  return v;
}

Vec3 vector_string(const Context& c, pugi::xml_node n, const std::string& text) {
  const std::vector<double> v = parse_numbers(c, n, text);
  if (v.size() != 3) c.fail(n, fmt::format("expected 3 values in \"{}\"", text));
  return Vec3(v[0], v[1], v[2]);
}

// Transform4f::look_at (include/mitsuba/core/transform.h): columns left, up, dir, origin.
Mat4 look_at(const Vec3& origin, const Vec3& target, Vec3 up) {
  const Vec3 dir = glm::normalize(target - origin);
  if (glm::length(up) == 0.0) {  // parser.cpp: a zero up is replaced by coordinate_system(dir)
    Vec3 s, t;
    orthonormal_basis(dir, s, t);
    up = s;
  }
  const Vec3 left = glm::normalize(glm::cross(up, dir));
  const Vec3 new_up = glm::cross(dir, left);
  Mat4 m(1.0);
  m[0] = glm::dvec4(left, 0.0);
  m[1] = glm::dvec4(new_up, 0.0);
  m[2] = glm::dvec4(dir, 0.0);
  m[3] = glm::dvec4(origin, 1.0);
  return m;
}
}  // namespace

// parser.cpp parse_transform_node: each element is applied after the ones before it, so the
// matrix is left-multiplied: M = T_new * M.
Mat4 parse_transform(const Context& c, pugi::xml_node transform) {
  Mat4 m(1.0);
  for (pugi::xml_node n : transform.children()) {
    if (n.type() != pugi::node_element) continue;
    const std::string tag = n.name();
    Mat4 step(1.0);
    if (tag == "translate") {
      step = translation_matrix(vector_attributes(c, n, 0.0));
    } else if (tag == "scale") {
      const Vec3 s = vector_attributes(c, n, 1.0);
      if (s.x == 0.0 || s.y == 0.0 || s.z == 0.0) c.fail(n, "a scale factor is 0");
      step = scale_matrix(s);
    } else if (tag == "rotate") {
      const Vec3 axis = vector_attributes(c, n, 0.0);
      if (glm::length(axis) == 0.0) c.fail(n, "rotation axis cannot be zero");
      step = rotation_matrix(axis, parse_number(c, n, c.required_attribute(n, "angle")));
    } else if (tag == "matrix") {
      const std::vector<double> v = parse_numbers(c, n, c.required_attribute(n, "value"));
      if (v.size() != 16 && v.size() != 9)
        c.fail(n, fmt::format("matrix must have 9 or 16 values, found {}", v.size()));
      const int size = v.size() == 16 ? 4 : 3;
      for (int r = 0; r < size; ++r)
        for (int col = 0; col < size; ++col) step[col][r] = v[r * size + col];  // row-major
      if (size == 4 &&
          (step[0][3] != 0.0 || step[1][3] != 0.0 || step[2][3] != 0.0 || step[3][3] != 1.0))
        c.fail(n, "a projective matrix (last row not 0 0 0 1) is not supported");
      if (std::abs(glm::determinant(Mat3(step))) < 1e-300) c.fail(n, "the matrix is singular");
    } else if (tag == "lookat") {
      const Vec3 origin = vector_string(c, n, c.required_attribute(n, "origin"));
      const Vec3 target = vector_string(c, n, c.required_attribute(n, "target"));
      const Vec3 up = c.attribute(n, "up") ? vector_string(c, n, *c.attribute(n, "up")) : Vec3(0.0);
      if (origin == target) c.fail(n, "invalid lookat transformation: origin == target");
      step = look_at(origin, target, up);
      if (!std::isfinite(step[0][0]) || !std::isfinite(step[1][1]))
        c.fail(n, "invalid lookat transformation: up is parallel to the view direction");
    } else {
      c.fail(n, fmt::format("unexpected <{}> inside <transform>; expected one of: translate, "
                            "rotate, scale, matrix, lookat",
                            tag));
    }
    m = step * m;
  }
  return m;
}

Json colour_json(const Color& c) {
  return Json::array({c.r, c.g, c.b});
}

Json matrix_json(const Mat4& m) {
  Json rows = Json::array();
  for (int r = 0; r < 4; ++r) rows.push_back(Json::array({m[0][r], m[1][r], m[2][r], m[3][r]}));
  return rows;
}

// Mitsuba 3's include/mitsuba/render/ior.h table.
double named_ior(const Context& c, pugi::xml_node node, const std::string& name) {
  static const std::vector<std::pair<const char*, double>> kTable = {
      {"vacuum", 1.0},      {"helium", 1.000036},        {"hydrogen", 1.000132},
      {"air", 1.000277},    {"carbon dioxide", 1.00045}, {"water", 1.3330},
      {"acetone", 1.36},    {"ethanol", 1.361},          {"carbon tetrachloride", 1.461},
      {"glycerol", 1.4729}, {"benzene", 1.501},          {"silicone oil", 1.52045},
      {"bromine", 1.661},   {"water ice", 1.31},         {"fused quartz", 1.458},
      {"pyrex", 1.470},     {"acrylic glass", 1.49},     {"polypropylene", 1.49},
      {"bk7", 1.5046},      {"sodium chloride", 1.544},  {"amber", 1.55},
      {"pet", 1.5750},      {"diamond", 2.419}};
  char* stop = nullptr;
  const double v = std::strtod(name.c_str(), &stop);
  if (!name.empty() && *stop == '\0') {
    if (!(v > 0.0)) c.fail(node, fmt::format("expected an index of refraction > 0, found {}", v));
    return v;
  }
  std::string list;
  for (const auto& [n, ior] : kTable) {
    if (name == n) return ior;
    list += (list.empty() ? "" : ", ") + std::string(n);
  }
  c.fail(node, fmt::format("unknown index of refraction '{}'; known: {}", name, list));
}

}  // namespace candela::mitsuba

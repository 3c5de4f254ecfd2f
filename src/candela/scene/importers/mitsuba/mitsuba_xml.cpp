// The XML walk of the Mitsuba 3 importer: files and <include>, $parameters (<default>), ids,
// locations "file:line: /scene/shape[3]/bsdf: ", and the properties of one plugin element.
// Conventions from Mitsuba 3's src/core/parser.cpp.
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <filesystem>

#include "candela/core/error.h"
#include "candela/scene/importers/mitsuba/mitsuba_parts.h"
#include "candela/scene/scene_json.h"
#include "candela/scene/scene_limits.h"

namespace candela::mitsuba {

namespace fs = std::filesystem;

int XmlFile::line_of(std::ptrdiff_t offset) const {
  if (offset < 0) return 0;
  const auto it =
      std::upper_bound(line_starts.begin(), line_starts.end(), static_cast<std::size_t>(offset));
  return static_cast<int>(it - line_starts.begin());
}

Context::Context(const std::string& path) : root_path(path) {
  out.format = "mitsuba3";
  load(path, nullptr, pugi::xml_node());
}

const XmlFile& Context::load(const std::string& path, const XmlFile* from, pugi::xml_node at) {
  auto file = std::make_unique<XmlFile>();
  file->path = path;
  try {
    file->text = read_scene_text(path);
  } catch (const InputError&) {
    if (from) fail(at, fmt::format("included file '{}' not found", path));
    throw;
  }
  file->line_starts.push_back(0);
  for (std::size_t i = 0; i < file->text.size(); ++i)
    if (file->text[i] == '\n') file->line_starts.push_back(i + 1);
  const pugi::xml_parse_result result =
      file->document.load_buffer(file->text.data(), file->text.size(), pugi::parse_default);
  if (!result)  // pugixml gives a byte offset: report it as a line (parser.cpp does the same)
    throw InputError(fmt::format("{}:{}: invalid XML: {}", path, file->line_of(result.offset),
                                 result.description()));
  const pugi::xml_node root = file->document.document_element();
  XmlFile& kept = *file;
  files_.push_back(std::move(file));
  check_depth(root);
  if (std::string(root.name()) != "scene")
    fail(root, fmt::format("expected a <scene> root element, found <{}>", root.name()));
  const pugi::xml_attribute version = root.attribute("version");
  if (!version) fail(root, "missing required attribute 'version' (e.g. version=\"3.0.0\")");
  const int major = std::atoi(version.value());
  if (!std::isdigit(static_cast<unsigned char>(version.value()[0])))
    fail(root, fmt::format("invalid version number \"{}\"", version.value()));
  kept.legacy = major < 2;
  return kept;
}

const XmlFile& Context::file_of(pugi::xml_node node) const {
  const pugi::xml_node root = node.root();
  for (const auto& f : files_)
    if (f->document == root) return *f;
  return *files_.front();
}

std::string Context::where(pugi::xml_node node) const {
  const XmlFile& file = file_of(node);
  // The XPath of the element: /scene/shape[3]/bsdf (an index where siblings share the name).
  std::vector<std::string> parts;
  for (pugi::xml_node n = node; n && n.type() == pugi::node_element; n = n.parent()) {
    int index = 0, count = 0;
    for (pugi::xml_node s = n.parent().first_child(); s; s = s.next_sibling()) {
      if (s.type() != pugi::node_element || std::string(s.name()) != n.name()) continue;
      ++count;
      if (s == n) index = count;
    }
    parts.push_back(count > 1 ? fmt::format("{}[{}]", n.name(), index) : std::string(n.name()));
  }
  std::string xpath;
  for (auto it = parts.rbegin(); it != parts.rend(); ++it) xpath += "/" + *it;
  return fmt::format("{}:{}: {}: ", file.path, file.line_of(node.offset_debug()), xpath);
}

void Context::fail(pugi::xml_node node, const std::string& what) const {
  throw InputError(where(node) + limits::one_line(what));  // an attribute may be megabytes
}

void Context::note(pugi::xml_node node, const std::string& what) {
  add_import_note(out, where(node) + what);
}

std::optional<std::string> Context::attribute(pugi::xml_node node, const char* name) const {
  const pugi::xml_attribute attr = node.attribute(name);
  if (!attr) return std::nullopt;
  std::string value = attr.value();
  if (value.find('$') == std::string::npos) return value;
  // Longest names first, so that $a does not replace the start of $ab (parser.cpp).
  std::vector<std::pair<std::string, std::string>> sorted(parameters.begin(), parameters.end());
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto& a, const auto& b) { return a.first.size() > b.first.size(); });
  std::string result;
  for (std::size_t i = 0; i < value.size();) {
    if (value[i] == '\\' && i + 1 < value.size() && value[i + 1] == '$') {
      result += '$';
      i += 2;
      continue;
    }
    if (value[i] != '$') {
      result += value[i++];
      continue;
    }
    bool replaced = false;
    for (const auto& [key, replacement] : sorted) {
      if (value.compare(i + 1, key.size(), key) == 0) {
        result += replacement;
        i += 1 + key.size();
        replaced = true;
        break;
      }
    }
    if (replaced) continue;
    std::size_t end = i + 1;
    while (end < value.size() &&
           (std::isalnum(static_cast<unsigned char>(value[end])) || value[end] == '_'))
      ++end;
    fail(node, fmt::format("undefined parameter ${} in {}=\"{}\" (define it with <default "
                           "name=\"{}\" value=\"...\"/>; command-line -D is not supported)",
                           value.substr(i + 1, end - i - 1), name, value,
                           value.substr(i + 1, end - i - 1)));
  }
  return result;
}

std::string Context::required_attribute(pugi::xml_node node, const char* name) const {
  const std::optional<std::string> value = attribute(node, name);
  if (!value) fail(node, fmt::format("<{}> needs a '{}' attribute", node.name(), name));
  return *value;
}

std::string Context::absolute_path(pugi::xml_node node, const std::string& file) const {
  const fs::path p(file);
  if (p.is_absolute()) return p.lexically_normal().string();
  const fs::path folder = fs::absolute(fs::path(file_of(node).path)).parent_path();
  return (folder / p).lexically_normal().string();
}

// pugixml parses without recursion, but the importer's walks (nested <bsdf>s, <transform>s)
// recurse once per level: refuse a document nested deeper than limits::kMaxXmlDepth, walking it
// without recursion (first child, next sibling, parent).
void Context::check_depth(pugi::xml_node root) const {
  std::size_t depth = 1;
  pugi::xml_node n = root;
  while (n) {
    if (pugi::xml_node child = n.first_child()) {
      n = child;
      if (++depth > limits::kMaxXmlDepth)
        fail(n, fmt::format("elements nested deeper than {} levels (docs/SCENE_FORMAT.md "
                            "\"Limits\")",
                            limits::kMaxXmlDepth));
      continue;
    }
    while (n && n != root && !n.next_sibling()) {
      n = n.parent();
      --depth;
    }
    if (!n || n == root) break;
    n = n.next_sibling();
  }
}

std::vector<pugi::xml_node> Context::scene_children(pugi::xml_node scene) {
  std::vector<pugi::xml_node> children;
  for (pugi::xml_node child : scene.children()) {
    if (child.type() != pugi::node_element) continue;
    if (std::string(child.name()) != "include") {
      children.push_back(child);
      continue;
    }
    const std::string path = absolute_path(child, required_attribute(child, "filename"));
    const std::string self =
        fs::absolute(fs::path(file_of(child).path)).lexically_normal().string();
    include_stack_.push_back(self);
    if (std::find(include_stack_.begin(), include_stack_.end(), path) != include_stack_.end())
      fail(child, fmt::format("'{}' includes itself (an include cycle)", path));
    const XmlFile& included = load(path, &file_of(child), child);
    const std::vector<pugi::xml_node> inner = scene_children(included.document.document_element());
    include_stack_.pop_back();
    children.insert(children.end(), inner.begin(), inner.end());
  }
  return children;
}

// ---------------------------------------------------------------------------------------------
namespace {

// Mitsuba 0.x names (camelCase) -> Mitsuba 3 names (parser.cpp camel_to_underscore_case).
std::string upgrade_name(const std::string& name) {
  std::string result;
  for (std::size_t i = 0; i < name.size(); ++i) {
    const char c = name[i];
    if (i > 0 && std::islower(static_cast<unsigned char>(name[i - 1])) &&
        std::isupper(static_cast<unsigned char>(c))) {
      result += '_';
      result += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      while (i + 1 < name.size() && std::isupper(static_cast<unsigned char>(name[i + 1])))
        result += static_cast<char>(std::tolower(static_cast<unsigned char>(name[++i])));
    } else {
      result += c;
    }
  }
  return result;
}

const std::set<std::string> kPropertyTags = {"float",    "integer", "boolean", "string",    "rgb",
                                             "spectrum", "point",   "vector",  "transform", "ref"};
}  // namespace

Props::Props(Context& context, pugi::xml_node element) : context_(&context), element_(element) {
  type_ = context.attribute(element, "type").value_or("");
  const bool legacy = context.file_of(element).legacy;
  for (pugi::xml_node child : element.children()) {
    if (child.type() != pugi::node_element) continue;
    const std::optional<std::string> name = context.attribute(child, "name");
    if (!name) continue;
    std::string key = legacy ? upgrade_name(*name) : *name;
    if (legacy && type_ == "diffuse" && key == "diffuse_reflectance") key = "reflectance";
    if (named_.count(key)) context.fail(child, fmt::format("property '{}' is given twice", key));
    named_[key] = child;
  }
}

bool Props::has(const std::string& name) const {
  return named_.count(name) != 0;
}

pugi::xml_node Props::node(const std::string& name) const {
  const auto it = named_.find(name);
  return it == named_.end() ? pugi::xml_node() : it->second;
}

void Props::mark_used(const std::string& name) {
  used_.insert(name);
}

namespace {
void expect_tag(const Context& c, pugi::xml_node node, std::initializer_list<const char*> tags) {
  std::string list;
  for (const char* t : tags) {
    if (std::string(node.name()) == t) return;
    list += (list.empty() ? "<" : ", <") + std::string(t) + ">";
  }
  c.fail(node, fmt::format("expected {}, found <{}>", list, node.name()));
}
}  // namespace

double Props::number(const std::string& name, double fallback) {
  const pugi::xml_node n = node(name);
  if (!n) return fallback;
  used_.insert(name);
  expect_tag(*context_, n, {"float", "integer"});
  return parse_number(*context_, n, context_->required_attribute(n, "value"));
}

int Props::integer(const std::string& name, int fallback) {
  const pugi::xml_node n = node(name);
  if (!n) return fallback;
  used_.insert(name);
  expect_tag(*context_, n, {"integer"});
  const double v = parse_number(*context_, n, context_->required_attribute(n, "value"));
  if (v != std::floor(v) || std::abs(v) > 2e9)
    context_->fail(n, fmt::format("expected an integer, found {}", v));
  return static_cast<int>(v);
}

bool Props::boolean(const std::string& name, bool fallback) {
  const pugi::xml_node n = node(name);
  if (!n) return fallback;
  used_.insert(name);
  expect_tag(*context_, n, {"boolean"});
  std::string v = context_->required_attribute(n, "value");
  for (char& ch : v) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  if (v == "true") return true;
  if (v == "false") return false;
  context_->fail(n, fmt::format("expected true or false, found \"{}\"", v));
}

std::string Props::string(const std::string& name, const std::string& fallback) {
  const pugi::xml_node n = node(name);
  if (!n) return fallback;
  used_.insert(name);
  expect_tag(*context_, n, {"string"});
  return context_->required_attribute(n, "value");
}

Vec3 Props::point(const std::string& name, const Vec3& fallback) {
  const pugi::xml_node n = node(name);
  if (!n) return fallback;
  used_.insert(name);
  expect_tag(*context_, n, {"point", "vector"});
  if (const auto value = context_->attribute(n, "value")) {
    const std::vector<double> v = parse_numbers(*context_, n, *value);
    if (v.size() == 1) return Vec3(v[0]);
    if (v.size() != 3) context_->fail(n, fmt::format("expected 3 values, found {}", v.size()));
    return Vec3(v[0], v[1], v[2]);
  }
  Vec3 p(0.0);
  const char* axes[3] = {"x", "y", "z"};
  for (int i = 0; i < 3; ++i)
    if (const auto a = context_->attribute(n, axes[i])) p[i] = parse_number(*context_, n, *a);
  return p;
}

Color Props::colour(const std::string& name, const Color& fallback) {
  const pugi::xml_node n = node(name);
  if (!n) return fallback;
  used_.insert(name);
  const std::string tag = n.name();
  if (tag == "float")
    return Color(parse_number(*context_, n, context_->required_attribute(n, "value")));
  if (tag != "rgb" && tag != "spectrum")
    context_->fail(
        n, fmt::format("expected <rgb>, <spectrum> or <float> for '{}', found <{}>", name, tag));
  if (tag == "spectrum" && (n.attribute("filename") || n.attribute("type")))
    context_->fail(n,
                   "a <spectrum> from a file or a spectrum plugin is not supported; give "
                   "<rgb> or <spectrum value=\"...\">");
  const std::string value = context_->required_attribute(n, "value");
  if (tag == "spectrum" && value.find(':') != std::string::npos) {
    // wavelength:value pairs: candela is RGB; the mean value is the nearest grey.
    double sum = 0.0;
    int count = 0;
    std::string token;
    for (std::size_t i = 0; i <= value.size(); ++i) {
      if (i == value.size() || value[i] == ',') {
        const std::size_t colon = token.find(':');
        if (colon == std::string::npos)
          context_->fail(n, fmt::format("expected wavelength:value pairs, found \"{}\"", token));
        sum += parse_number(*context_, n, token.substr(colon + 1));
        ++count;
        token.clear();
      } else {
        token += value[i];
      }
    }
    context_->note(n, fmt::format("spectrum '{}' given as wavelength:value pairs: replaced by the "
                                  "grey of its mean value {}",
                                  name, sum / count));
    return Color(sum / count);
  }
  const std::vector<double> v = parse_numbers(*context_, n, value);
  if (v.size() == 1) return Color(v[0]);
  if (v.size() == 3 && tag == "rgb") return Color(v[0], v[1], v[2]);
  context_->fail(n, fmt::format("expected 1 or 3 values, found {}", v.size()));
}

Mat4 Props::transform(const std::string& name) {
  const pugi::xml_node n = node(name);
  if (!n) return Mat4(1.0);
  used_.insert(name);
  expect_tag(*context_, n, {"transform"});
  return parse_transform(*context_, n);
}

namespace {
pugi::xml_node resolve_ref(Context& c, pugi::xml_node n) {
  if (std::string(n.name()) != "ref") return n;
  const std::string id = c.required_attribute(n, "id");
  const auto it = c.ids.find(id);
  if (it == c.ids.end()) {
    std::string known;
    for (const auto& [k, v] : c.ids) known += (known.empty() ? "" : ", ") + k;
    c.fail(n, fmt::format("unknown id '{}'; defined ids: {}", id, known.empty() ? "none" : known));
  }
  return it->second;
}
}  // namespace

pugi::xml_node Props::object(const std::string& name) {
  const pugi::xml_node n = node(name);
  if (!n) return n;
  const std::string tag = n.name();
  if (tag != "ref" && kPropertyTags.count(tag)) return pugi::xml_node();
  used_.insert(name);
  return resolve_ref(*context_, n);
}

std::vector<pugi::xml_node> Props::children(const char* tag) {
  std::vector<pugi::xml_node> result;
  for (pugi::xml_node child : element_.children()) {
    if (child.type() != pugi::node_element) continue;
    const std::string name = child.name();
    if (name == "ref") {
      // An unnamed reference (or one named after its type, as <ref name="bsdf" id=...>).
      const std::optional<std::string> n = context_->attribute(child, "name");
      if (n && *n != tag) continue;
      if (n) used_.insert(*n);
      const pugi::xml_node target = resolve_ref(*context_, child);
      if (std::string(target.name()) == tag) result.push_back(target);
      continue;
    }
    if (name == tag && !child.attribute("name")) result.push_back(child);
  }
  return result;
}

void Props::report_unused() {
  for (const auto& [name, n] : named_) {
    if (used_.count(name)) continue;
    context_->note(n, fmt::format("<{} type=\"{}\">: parameter '{}' is not used by candela's "
                                  "importer (ignored)",
                                  element_.name(), type_, name));
  }
  // Unnamed children that are neither objects read by the caller nor known tags.
  for (pugi::xml_node child : element_.children()) {
    if (child.type() != pugi::node_element || child.attribute("name")) continue;
    const std::string tag = child.name();
    if (tag == "bsdf" || tag == "emitter" || tag == "ref" || tag == "film" || tag == "sampler" ||
        tag == "rfilter" || tag == "texture")
      continue;
    context_->fail(child, fmt::format("unexpected <{}> inside <{}>", tag, element_.name()));
  }
}

}  // namespace candela::mitsuba

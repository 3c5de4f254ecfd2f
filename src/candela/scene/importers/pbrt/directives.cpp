// The directive loop of a pbrt-v4 file (pbrt-v4 src/pbrt/parser.cpp parse(), and the
// transform and attribute semantics of src/pbrt/scene.cpp BasicSceneBuilder).
#include <glm/gtc/matrix_transform.hpp>

#include <functional>
#include <map>

#include "candela/core/error.h"
#include "candela/scene/importers/pbrt/context.h"
#include "candela/scene/importers/pbrt/transforms.h"
#include "candela/scene/scene_limits.h"
#include "candela/scene/transform.h"

namespace candela::pbrt {

namespace {

std::string directive_list();

double number(Context& ctx, const std::string& directive) {
  std::optional<Token> t = ctx.tokens.next();
  if (!t)
    throw InputError(ctx.tokens.where_end() + ": " + directive +
                     ": expected a number, found the end of the file");
  if (t->quoted || t->text == "[" || t->text == "]")
    throw InputError(ctx.tokens.where(*t) + ": " + directive + ": expected a number, found '" +
                     limits::quote(t->text) + "'");
  try {
    size_t used = 0;
    const double v = std::stod(t->text, &used);
    if (used == t->text.size()) return v;
  } catch (const std::exception&) {
  }
  throw InputError(ctx.tokens.where(*t) + ": " + directive + ": expected a number, found '" +
                   limits::quote(t->text) + "'");
}

// n numbers, optionally inside [ ] (Transform and ConcatTransform are written with brackets).
std::vector<double> numbers(Context& ctx, const std::string& directive, int n) {
  std::optional<Token> t = ctx.tokens.next();
  const bool bracket = t && !t->quoted && t->text == "[";
  if (t && !bracket) ctx.tokens.unget(*t);
  std::vector<double> v;
  for (int i = 0; i < n; ++i) v.push_back(number(ctx, directive));
  if (bracket) {
    std::optional<Token> close = ctx.tokens.next();
    if (!close || close->quoted || close->text != "]")
      throw InputError((close ? ctx.tokens.where(*close) : ctx.tokens.where_end()) + ": " +
                       directive + ": unbalanced '[': expected ']' after " + std::to_string(n) +
                       " numbers, found " +
                       (close ? "'" + close->text + "'" : "the end of the file"));
  }
  return v;
}

std::string quoted(Context& ctx, const std::string& directive, const char* what) {
  std::optional<Token> t = ctx.tokens.next();
  if (!t || !t->quoted)
    throw InputError((t ? ctx.tokens.where(*t) : ctx.tokens.where_end()) + ": " + directive +
                     ": expected " + what + " in quotes, found " +
                     (t ? "'" + t->text + "'" : "the end of the file"));
  return t->text;
}

void require_world(Context& ctx, bool world, const std::string& directive,
                   const std::string& where) {
  if (ctx.in_world != world)
    throw InputError(where + ": " + directive + ": not allowed " +
                     (world ? "before WorldBegin" : "after WorldBegin"));
}

void end_object_checks(Context& ctx, const std::string& where) {
  if (ctx.object)
    throw InputError(where + ": ObjectBegin \"" + *ctx.object + "\" at " + ctx.object_where +
                     " is never ended (expected ObjectEnd)");
}

void handle(Context& ctx, const Token& tok) {
  const std::string& d = tok.text;
  const std::string where = ctx.tokens.where(tok);
  GraphicsState& gs = ctx.gs;
  const auto params = [&]() { return parse_params(ctx.tokens); };
  if (d == "AttributeBegin" || d == "TransformBegin") {
    ctx.stack.emplace_back(d == "AttributeBegin" ? 'a' : 't', gs);
  } else if (d == "AttributeEnd" || d == "TransformEnd") {
    const char kind = d == "AttributeEnd" ? 'a' : 't';
    if (ctx.stack.empty() || ctx.stack.back().first != kind)
      throw InputError(where + ": " + d + ": unmatched (no open " +
                       (kind == 'a' ? "AttributeBegin" : "TransformBegin") + ")");
    if (kind == 'a') {
      gs = ctx.stack.back().second;
    } else {
      gs.ctm = ctx.stack.back().second.ctm;  // TransformEnd restores the transform only
    }
    ctx.stack.pop_back();
  } else if (d == "Identity") {
    gs.ctm = Mat4(1.0);
  } else if (d == "Translate") {
    const std::vector<double> v = numbers(ctx, d, 3);
    gs.ctm = gs.ctm * translation_matrix(Vec3(v[0], v[1], v[2]));
  } else if (d == "Scale") {
    const std::vector<double> v = numbers(ctx, d, 3);
    gs.ctm = gs.ctm * scale_matrix(Vec3(v[0], v[1], v[2]));
  } else if (d == "Rotate") {
    const std::vector<double> v = numbers(ctx, d, 4);
    if (v[1] == 0 && v[2] == 0 && v[3] == 0)
      throw InputError(where + ": Rotate: expected a non-zero axis, found 0 0 0");
    gs.ctm = gs.ctm * rotate_matrix(v[0], Vec3(v[1], v[2], v[3]));
  } else if (d == "LookAt") {
    const std::vector<double> v = numbers(ctx, d, 9);
    const std::optional<Mat4> m =
        look_at_matrix(Vec3(v[0], v[1], v[2]), Vec3(v[3], v[4], v[5]), Vec3(v[6], v[7], v[8]));
    if (!m)
      throw InputError(where +
                       ": LookAt: the up vector is parallel to the view direction "
                       "(or the eye equals the look-at point)");
    gs.ctm = gs.ctm * *m;
  } else if (d == "Transform" || d == "ConcatTransform") {
    const Mat4 m = matrix_from_pbrt(numbers(ctx, d, 16));
    gs.ctm = d == "Transform" ? m : gs.ctm * m;
  } else if (d == "CoordinateSystem") {
    ctx.coordinate_systems[quoted(ctx, d, "a name")] = gs.ctm;
  } else if (d == "CoordSysTransform") {
    const std::string name = quoted(ctx, d, "a name");
    const auto it = ctx.coordinate_systems.find(name);
    if (it == ctx.coordinate_systems.end()) {
      std::string known;
      for (const auto& [n, m] : ctx.coordinate_systems) known += (known.empty() ? "" : ", ") + n;
      throw InputError(where + ": CoordSysTransform: unknown coordinate system '" + name +
                       "'; defined: " + (known.empty() ? "none" : known));
    }
    gs.ctm = it->second;
  } else if (d == "ReverseOrientation") {
    gs.reverse_orientation = !gs.reverse_orientation;
  } else if (d == "Camera") {
    require_world(ctx, false, d, where);
    ctx.camera.type = quoted(ctx, d, "a camera type");
    ctx.camera.params = params();
    ctx.camera.where = where;
    ctx.camera.camera_from_world = gs.ctm;
    // pbrt-v4 scene.cpp Camera(): the "camera" coordinate system is world-from-camera.
    ctx.coordinate_systems["camera"] = glm::inverse(gs.ctm);
  } else if (d == "Film" || d == "Sampler" || d == "Integrator") {
    require_world(ctx, false, d, where);
    const std::string type = quoted(ctx, d, "a type");
    ParamList p = params();
    std::optional<ParamList>& slot = d == "Film"      ? ctx.film
                                     : d == "Sampler" ? ctx.sampler
                                                      : ctx.integrator;
    slot = std::move(p);
    (d == "Film"      ? ctx.film_where
     : d == "Sampler" ? ctx.sampler_where
                      : ctx.integrator_where) = type + "@" + where;
  } else if (d == "WorldBegin") {
    require_world(ctx, false, d, where);
    ctx.in_world = true;
    gs.ctm = Mat4(1.0);
    ctx.coordinate_systems["world"] = gs.ctm;
    write_camera(ctx);
  } else if (d == "WorldEnd") {
    // pbrt-v3's end of the world block; pbrt-v4 accepts and ignores it.
  } else if (d == "Include" || d == "Import") {
    const std::string file = ctx.resolve(quoted(ctx, d, "a file name"), where, d);
    ctx.tokens.push(std::make_unique<Tokenizer>(file, where + ": " + d + ": "));
  } else if (d == "Shape") {
    require_world(ctx, true, d, where);
    const std::string type = quoted(ctx, d, "a shape type");
    shape_directive(ctx, type, params(), where);
  } else if (d == "LightSource") {
    require_world(ctx, true, d, where);
    const std::string type = quoted(ctx, d, "a light type");
    light_directive(ctx, type, params(), where);
  } else if (d == "AreaLightSource") {
    require_world(ctx, true, d, where);
    const std::string type = quoted(ctx, d, "an area light type");
    area_light_directive(ctx, type, params(), where);
  } else if (d == "Material") {
    require_world(ctx, true, d, where);
    const std::string type = quoted(ctx, d, "a material type");
    const std::string name = type + "@" + where.substr(where.find_last_of('/') + 1);
    material_directive(ctx, name, type, params(), where);
    gs.material = name;
  } else if (d == "MakeNamedMaterial") {
    require_world(ctx, true, d, where);
    const std::string name = quoted(ctx, d, "a material name");
    ParamList p = params();
    const Param* type = p.find("type");
    if (!type)
      throw InputError(where + ": MakeNamedMaterial \"" + name +
                       "\": missing the parameter \"string type\"");
    material_directive(ctx, name, p.get_string("type", ""), p, where);
    ctx.named_materials[name] = name;
  } else if (d == "NamedMaterial") {
    require_world(ctx, true, d, where);
    const std::string name = quoted(ctx, d, "a material name");
    const auto it = ctx.named_materials.find(name);
    if (it == ctx.named_materials.end()) {
      std::string known;
      for (const auto& [n, m] : ctx.named_materials) known += (known.empty() ? "" : ", ") + n;
      throw InputError(where + ": NamedMaterial: unknown material '" + name +
                       "'; defined: " + (known.empty() ? "none" : known));
    }
    gs.material = it->second;
  } else if (d == "Texture") {
    require_world(ctx, true, d, where);
    const std::string name = quoted(ctx, d, "a texture name");
    const std::string value_type = quoted(ctx, d, "\"spectrum\" or \"float\"");
    const std::string cls = quoted(ctx, d, "a texture class");
    texture_directive(ctx, name, value_type, cls, params(), where);
  } else if (d == "ObjectBegin") {
    require_world(ctx, true, d, where);
    end_object_checks(ctx, where);
    ctx.object = quoted(ctx, d, "an object name");
    ctx.object_where = where;
    if (!ctx.objects.insert(*ctx.object).second)
      throw InputError(where + ": ObjectBegin: object '" + *ctx.object + "' is already defined");
    ctx.document()["objects"][*ctx.object] = Json::array();
    ctx.stack.emplace_back('o', gs);  // pbrt-v4: ObjectBegin also begins an attribute block
  } else if (d == "ObjectEnd") {
    if (!ctx.object || ctx.stack.empty() || ctx.stack.back().first != 'o')
      throw InputError(where + ": ObjectEnd: unmatched (no open ObjectBegin)");
    gs = ctx.stack.back().second;
    ctx.stack.pop_back();
    ctx.object.reset();
  } else if (d == "ObjectInstance") {
    require_world(ctx, true, d, where);
    const std::string name = quoted(ctx, d, "an object name");
    if (ctx.object)
      throw InputError(where +
                       ": ObjectInstance: not allowed inside ObjectBegin (nested instancing)");
    if (!ctx.objects.count(name))
      throw InputError(where + ": ObjectInstance: unknown object '" + name + "'");
    // World = ctm_instance * ctm_shape (pbrt-v4 scene.cpp ObjectInstance); mirrored:
    // F ctm_i ctm_s = (F ctm_i F)(F ctm_s).
    Mat4 m = ctx.to_candela(gs.ctm);
    if (ctx.mirror) m = m * ctx.to_candela(Mat4(1.0));
    ctx.document()["shapes"].push_back(
        {{"type", "instance"}, {"object", name}, {"transform", matrix_json(m)}});
  } else if (d == "PixelFilter" || d == "ColorSpace" || d == "Option" || d == "Accelerator" ||
             d == "MakeNamedMedium" || d == "MediumInterface" || d == "Attribute" ||
             d == "TransformTimes" || d == "ActiveTransform") {
    // Directives that take words or numbers rather than a parameter list.
    if (d == "ActiveTransform") {  // ActiveTransform StartTime | EndTime | All
      const std::optional<Token> t = ctx.tokens.next();
      if (!t || t->quoted || (t->text != "StartTime" && t->text != "EndTime" && t->text != "All"))
        throw InputError(where + ": ActiveTransform: expected StartTime, EndTime or All");
      if (t->text != "All")
        ctx.note(where, d + " " + t->text,
                 "ignored: transforms apply to both times (candela has no motion blur)");
      return;
    }
    if (d == "TransformTimes") {
      numbers(ctx, d, 2);
      ctx.note(where, d, "ignored (candela has no motion blur)");
      return;
    }
    if (d == "MediumInterface") {
      quoted(ctx, d, "a medium name");
      std::optional<Token> t = ctx.tokens.next();
      if (t && !t->quoted) ctx.tokens.unget(*t);
      ctx.note(where, d, "ignored (participating media are not imported)");
      return;
    }
    const std::string arg = quoted(ctx, d, "a name");
    if (d == "Option") {  // Option "type name" value, or [ values ]
      std::optional<Token> t = ctx.tokens.next();
      if (t && !t->quoted && t->text == "[")
        while ((t = ctx.tokens.next()) && (t->quoted || t->text != "]")) {
        }
    } else {
      params();
    }
    ctx.note(where, d + " \"" + arg + "\"", "ignored");
  } else {
    throw InputError(where + ": unknown directive '" + limits::quote(d) +
                     "'; known: " + directive_list());
  }
}

std::string directive_list() {
  return "AttributeBegin, AttributeEnd, AreaLightSource, Camera, ConcatTransform, "
         "CoordinateSystem, CoordSysTransform, Film, Identity, Import, Include, Integrator, "
         "LightSource, LookAt, MakeNamedMaterial, Material, NamedMaterial, ObjectBegin, "
         "ObjectEnd, ObjectInstance, ReverseOrientation, Rotate, Sampler, Scale, Shape, "
         "Texture, Transform, TransformBegin, TransformEnd, Translate, WorldBegin (ignored: "
         "Accelerator, ActiveTransform, Attribute, ColorSpace, MakeNamedMedium, "
         "MediumInterface, Option, PixelFilter, TransformTimes)";
}

}  // namespace

void parse_file(Context& ctx) {
  while (std::optional<Token> tok = ctx.tokens.next()) {
    if (tok->quoted || tok->text == "[" || tok->text == "]")
      throw InputError(ctx.tokens.where(*tok) + ": expected a directive, found " +
                       (tok->quoted ? "\"" + limits::quote(tok->text) + "\""
                                    : "'" + limits::quote(tok->text) + "'") +
                       (tok->text == "]" ? " (unbalanced ']')" : ""));
    handle(ctx, *tok);
  }
  const std::string end = ctx.tokens.where_end();
  end_object_checks(ctx, end);
  if (!ctx.in_world) write_camera(ctx);
  if (!ctx.stack.empty())
    ctx.note(end, ctx.stack.back().first == 'a' ? "AttributeBegin" : "TransformBegin",
             "not closed at the end of the file");
}

}  // namespace candela::pbrt

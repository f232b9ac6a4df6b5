#include "techniques/manifest.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <initializer_list>
#include <map>
#include <optional>
#include <system_error>

#include <toml++/toml.h>

#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "core/fnv_hash.hpp"
#include "core/input_file.hpp"
#include "techniques/loop_defines.hpp"

namespace texbench {
namespace {

// Every message is "file:line: ...": where in the manifest, then what to do about it.
struct Reader {
  std::string where;

  [[noreturn]] void fail(const toml::node& at, const std::string& what) const {
    throw UsageError(where + ":" + std::to_string(at.source().begin.line) + ": " + what);
  }
  [[noreturn]] void failAt(const toml::source_region& at, const std::string& what) const {
    throw UsageError(where + ":" + std::to_string(at.begin.line) + ": " + what);
  }

  // An unknown key is refused with the known ones listed: a misspelt key silently ignored would
  // measure something other than what the user wrote.
  void onlyKeys(const toml::table& t, std::initializer_list<std::string_view> known, std::string_view section) const {
    for (const auto& [key, node] : t) {
      if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
      std::string list;
      for (const std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      failAt(key.source(), "unknown key '" + std::string(key.str()) + "' in " + std::string(section) +
                               "; the keys there: " + list);
    }
  }

  std::string text(const toml::table& t, std::string_view key, bool required, std::string_view section) const {
    const toml::node* n = t.get(key);
    if (!n) {
      if (required) failAt(t.source(), std::string(section) + " needs " + std::string(key) + " = \"...\"");
      return {};
    }
    if (!n->is_string()) fail(*n, std::string(key) + " must be a string in quotes");
    return std::string(n->as_string()->get());
  }

  std::optional<double> number(const toml::table& t, std::string_view key) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    if (n->is_integer()) return static_cast<double>(n->as_integer()->get());
    if (!n->is_floating_point() || !std::isfinite(n->as_floating_point()->get()))
      fail(*n, std::string(key) + " must be a finite number");
    return n->as_floating_point()->get();
  }

  std::optional<int> integer(const toml::table& t, std::string_view key, int min, int max) const {
    const toml::node* n = t.get(key);
    if (!n) return std::nullopt;
    if (!n->is_integer()) fail(*n, std::string(key) + " must be a whole number");
    const std::int64_t v = n->as_integer()->get();
    if (v < min || v > max)
      fail(*n, std::string(key) + " " + std::to_string(v) + " is outside " + std::to_string(min) + ".." +
                   std::to_string(max));
    return static_cast<int>(v);
  }

  bool flag(const toml::table& t, std::string_view key) const {
    const toml::node* n = t.get(key);
    if (!n) return false;
    if (!n->is_boolean()) fail(*n, std::string(key) + " must be true or false");
    return n->as_boolean()->get();
  }

  // An array of strings, each checked against `allowed` when given.
  std::vector<std::string> words(const toml::table& t, std::string_view key,
                                 std::initializer_list<std::string_view> allowed = {}) const {
    std::vector<std::string> out;
    const toml::node* n = t.get(key);
    if (!n) return out;
    if (!n->is_array()) fail(*n, std::string(key) + " must be an array of strings, e.g. [\"a\", \"b\"]");
    for (const toml::node& e : *n->as_array()) {
      if (!e.is_string()) fail(e, std::string(key) + " must hold strings only");
      std::string w(e.as_string()->get());
      if (allowed.size() && std::find(allowed.begin(), allowed.end(), w) == allowed.end()) {
        std::string list;
        for (const std::string_view a : allowed) list += (list.empty() ? "" : ", ") + std::string(a);
        fail(e, "'" + w + "' is not one of " + std::string(key) + "'s words: " + list);
      }
      if (std::find(out.begin(), out.end(), w) != out.end()) fail(e, "'" + w + "' is given twice in " + std::string(key));
      out.push_back(std::move(w));
    }
    return out;
  }
};

bool identifier(std::string_view s) {
  if (s.empty() || !(std::isalpha(static_cast<unsigned char>(s[0])) || s[0] == '_')) return false;
  return std::all_of(s.begin(), s.end(), [](unsigned char c) { return std::isalnum(c) || c == '_'; });
}

// Names go into config strings (`name:key=value`) and file names: lower case, digits, '-'.
bool lowerName(std::string_view s) {
  if (s.empty() || s.size() > 40 || !(std::islower(static_cast<unsigned char>(s[0])) || std::isdigit(static_cast<unsigned char>(s[0]))))
    return false;
  return std::all_of(s.begin(), s.end(),
                     [](unsigned char c) { return std::islower(c) || std::isdigit(c) || c == '-'; });
}

// What texbench defines and sets itself: a manifest that took one of these names would switch
// texbench's own code (SHADOW under shadow=off) or collide with the uniforms it sets every pass.
bool reservedDefine(std::string_view n) {
  for (const std::string_view p : {"REPEAT_", "STEPS_", "LOOP_UNIFORM_", "DYNAMIC_", "TEXBENCH_", "GL_", "gl_", "__"})
    if (n.starts_with(p)) return true;
  return n == "SHADOW" || n == "COUNT_STEPS" || n == "COUNT_STEP" || n == "COUNT_STEPS_ADD";
}
// Why a define's value cannot follow `#define NAME` on one line ("" when it can): a control
// character (a NUL ends the string the driver reads), a comment that would swallow the stage's
// next lines ("/*") or end one that is not there, a backslash that would join the next line.
std::string badDefineValue(std::string_view v) {
  if (std::any_of(v.begin(), v.end(), [](char c) { return static_cast<unsigned char>(c) < 0x20 || c == 0x7f; }))
    return "holds a control character; a define's value is one line of GLSL";
  if (std::any_of(v.begin(), v.end(), [](char c) { return static_cast<unsigned char>(c) >= 0x80; }))
    return "holds a character outside ASCII, which GLSL's character set lacks (a stricter driver refuses it)";
  for (const std::string_view bad : {"/*", "*/", "//"})
    if (v.find(bad) != std::string_view::npos)
      return "holds a comment mark ('" + std::string(bad) + "'), which would comment out the stage's next lines";
  if (v.find('\\') != std::string_view::npos) return "holds a backslash, which would join the stage's next line to it";
  return {};
}

bool reservedUniform(std::string_view n) {
  for (const std::string_view u : {"u_model", "u_view_proj", "u_eye", "u_light_dir", "u_material", "u_world_per_uv",
                                   "u_albedo", "u_height", "u_normal_map", "u_emboss", "u_cone"})
    if (n == u) return true;
  return n.starts_with("u_steps_") || n.starts_with("gl_");
}

// The fields a config string already uses: a parameter of one of these names could not be given.
constexpr std::string_view kReservedParams[] = {"mesh", "tess", "mapping", "texture", "texture-size", "steps",
                                                "form", "view", "shadow", "size", "name"};

std::vector<Form> parseForms(const Reader& r, const toml::table& t, std::string_view key) {
  std::vector<Form> forms;
  const std::vector<std::string> names =
      r.words(t, key, {"none", "unrolled", "const", "uniform", "dynamic", "one-pass", "multi-pass"});
  for (const std::string& n : names) forms.push_back(*parseForm(n));
  return forms;
}

unsigned parseMaps(const Reader& r, const toml::table& t) {
  unsigned maps = 0;
  for (const std::string& m : r.words(t, "maps", {"albedo", "height", "normal", "emboss", "cone"})) {
    if (m == "albedo") maps |= kAlbedoMap;
    if (m == "height") maps |= kHeightMap;
    if (m == "normal") maps |= kNormalMap;
    if (m == "emboss") maps |= kEmbossMap;
    if (m == "cone") maps |= kConeMap;
  }
  return maps;
}

GlVersion parseVersion(const Reader& r, const toml::table& t) {
  if (!t.get("min_gl")) return {3, 3};
  const std::string v = r.text(t, "min_gl", false, "");
  const bool ok = v.size() == 3 && std::isdigit(static_cast<unsigned char>(v[0])) && v[1] == '.' &&
                  std::isdigit(static_cast<unsigned char>(v[2]));
  const GlVersion g{ok ? v[0] - '0' : 0, ok ? v[2] - '0' : 0};
  // The versions there are: 3.3, then 4.0 to 4.6 (no 3.4 or 3.5).
  if (!ok || g < GlVersion{3, 3} || GlVersion{4, 6} < g || (g.major == 3 && g.minor != 3))
    r.fail(*t.get("min_gl"), "min_gl \"" + v + "\" is not a GL version: \"3.3\" or \"4.0\" to \"4.6\"");
  return g;
}

StepsSpec parseMarch(const Reader& r, const toml::table& m) {
  r.onlyKeys(m, {"steps", "binary_steps", "min_steps", "max_steps", "min_binary_steps"}, "[march]");
  StepsSpec s;
  s.linear = true;
  s.max = r.integer(m, "max_steps", 1, 4096).value_or(256);
  s.min = r.integer(m, "min_steps", 1, s.max).value_or(1);
  const std::optional<int> steps = r.integer(m, "steps", s.min, s.max);
  if (!steps) r.failAt(m.source(), "[march] needs steps = N, the default step count");
  s.default_linear = *steps;
  if (const std::optional<int> b = r.integer(m, "binary_steps", 0, s.max)) {
    s.binary = true;
    s.default_binary = *b;
    s.binary_min = r.integer(m, "min_binary_steps", 0, s.max).value_or(1);
    if (s.default_binary < s.binary_min)
      r.fail(*m.get("binary_steps"), "binary_steps " + std::to_string(*b) + " is below min_binary_steps " +
                                        std::to_string(s.binary_min));
  } else if (m.get("min_binary_steps")) {
    r.fail(*m.get("min_binary_steps"), "min_binary_steps without binary_steps: give binary_steps, the default count");
  }
  return s;
}

ParamSpec parseParam(const Reader& r, const toml::table& p) {
  r.onlyKeys(p, {"name", "default", "min", "max", "description", "uniform", "switch"}, "[[param]]");
  ParamSpec s;
  s.name = r.text(p, "name", true, "[[param]]");
  if (!lowerName(s.name) || !std::islower(static_cast<unsigned char>(s.name[0])))
    r.fail(*p.get("name"), "parameter name '" + s.name + "' must be lower case letters, digits and '-', from a letter");
  if (std::find(std::begin(kReservedParams), std::end(kReservedParams), s.name) != std::end(kReservedParams))
    r.fail(*p.get("name"), "parameter name '" + s.name + "' is a config field already; choose another");
  const std::optional<double> min = r.number(p, "min");
  const std::optional<double> max = r.number(p, "max");
  if (!min || !max)
    r.failAt(p.source(), "parameter '" + s.name + "' has no range: give min = ... and max = ..., the values it accepts");
  if (!(*min <= *max)) r.failAt(p.source(), "parameter '" + s.name + "': min is above max");
  s.min = *min;
  s.max = *max;
  const std::optional<double> d = r.number(p, "default");
  if (!d) r.failAt(p.source(), "parameter '" + s.name + "' needs default = ..., the value it takes unless asked");
  if (*d < s.min || *d > s.max) r.fail(*p.get("default"), "parameter '" + s.name + "': default is outside min..max");
  s.default_value = *d;
  s.description = r.text(p, "description", true, "[[param]]");
  s.uniform = r.text(p, "uniform", false, "[[param]]");
  s.switch_define = r.text(p, "switch", false, "[[param]]");
  if (!s.uniform.empty() && !identifier(s.uniform))
    r.fail(*p.get("uniform"), "uniform '" + s.uniform + "' is not a GLSL name");
  if (!s.uniform.empty() && reservedUniform(s.uniform))
    r.fail(*p.get("uniform"), "uniform '" + s.uniform + "' is one texbench sets itself; choose another name");
  if (!s.switch_define.empty() && !identifier(s.switch_define))
    r.fail(*p.get("switch"), "switch '" + s.switch_define + "' is not a GLSL macro name");
  if (!s.switch_define.empty() && reservedDefine(s.switch_define))
    r.fail(*p.get("switch"), "switch '" + s.switch_define + "' is a macro texbench defines itself; choose another name");
  if (s.uniform.empty() == s.switch_define.empty())
    r.failAt(p.source(), "parameter '" + s.name +
                             "' needs one of uniform = \"u_name\" (the float it sets) or switch = \"NAME\" (defined at 0.5 or more)");
  return s;
}

PassSpec parsePass(const Reader& r, const toml::table& p, const std::vector<Form>& technique_forms) {
  r.onlyKeys(p, {"stages", "defines", "blend", "patches", "forms"}, "[[pass]]");
  PassSpec s;
  s.stages = r.words(p, "stages");
  if (s.stages.empty()) r.failAt(p.source(), "[[pass]] needs stages = [\"common/surface.vert\", \"yours.frag\"]");
  if (const toml::node* d = p.get("defines")) {
    if (!d->is_table()) r.fail(*d, "defines must be a table, e.g. defines = { OCCLUSION = \"1\" }");
    for (const auto& [key, value] : *d->as_table()) {
      if (!identifier(key.str())) r.failAt(key.source(), "define '" + std::string(key.str()) + "' is not a GLSL macro name");
      if (reservedDefine(key.str()))
        r.failAt(key.source(), "define '" + std::string(key.str()) +
                                   "' is a macro texbench defines itself (loops, steps, SHADOW); choose another name");
      const std::string name(key.str());
      if (!value.is_string()) r.fail(value, "define " + name + " must be a string in quotes, e.g. " + name + " = \"1\"");
      const std::string v(value.as_string()->get());
      if (const std::string why = badDefineValue(v); !why.empty())
        r.fail(value, "define " + name + " = " + quoteValue(v) + " " + why);
      s.defines.push_back({name, v});
    }
  }
  const std::string blend = r.text(p, "blend", false, "[[pass]]");
  if (blend == "add") s.blend = Blend::add;
  else if (blend == "modulate2x") s.blend = Blend::modulate2x;
  else if (!blend.empty() && blend != "none")
    r.fail(*p.get("blend"), "blend '" + blend + "' is not one of none, add, modulate2x");
  s.patches = r.flag(p, "patches");
  s.forms = parseForms(r, p, "forms");
  if (p.get("forms") && s.forms.empty())
    r.fail(*p.get("forms"), "the pass's forms is empty: name the forms it is drawn in, or leave the key out (every form)");
  for (const Form f : s.forms)
    if (std::find(technique_forms.begin(), technique_forms.end(), f) == technique_forms.end())
      r.fail(*p.get("forms"), "the pass draws in form '" + std::string(formName(f)) + "', which the technique's forms lack");
  return s;
}

// What only the whole manifest can say: forms that fit the march, a height field's scale.
void checkWhole(const Reader& r, const toml::table& doc, const TechniqueInfo& t) {
  const auto at = [&](std::string_view key) -> const toml::node& {
    const toml::node* n = doc.get(key);
    return n ? *n : static_cast<const toml::node&>(doc);
  };
  for (const Form f : t.forms) {
    const bool loop = f == Form::unrolled || f == Form::constant || f == Form::uniform || f == Form::dynamic;
    if (loop && !t.marches())
      r.fail(at("forms"), "form '" + std::string(formName(f)) + "' is a loop form: it needs a [march] with steps = N");
    // A march is measured by its loop forms (unrolled against uniform-bound); 'none' or a pass
    // form would draw it with no loop defined at all.
    if (!loop && t.marches())
      r.fail(at(doc.get("forms") ? "forms" : "march"),
             std::string("a technique with a [march] has loop forms only: ") +
                 (doc.get("forms") ? "not '" + std::string(formName(f)) + "'; " : "") +
                 "forms = [\"uniform\", \"const\", \"unrolled\"] (and \"dynamic\" if it has one)");
  }
  if (t.forms.size() > 1 && std::find(t.forms.begin(), t.forms.end(), Form::none) != t.forms.end())
    r.fail(at("forms"), "form 'none' is for a technique with one form; drop it or the others");
  if (t.has_shadow && !t.marches()) r.fail(at("shadow"), "shadow = true marches towards the light: it needs a [march]");
  if (t.height_field && !t.param("scale"))
    r.fail(at("height_field"), "height_field = true needs a [[param]] named scale (the relief depth its maps are derived for)");
  for (const PassSpec& p : t.passes)
    if (p.patches && !t.needs_tessellation)
      r.failAt(doc.source(), "a pass draws patches: add needs = [\"tessellation\"] (and min_gl = \"4.0\")");
  if (!t.passes.empty())
    for (const Form f : t.forms)
      if (std::none_of(t.passes.begin(), t.passes.end(), [f](const PassSpec& p) {
            return p.forms.empty() || std::find(p.forms.begin(), p.forms.end(), f) != p.forms.end();
          }))
        r.fail(at("forms"), "no [[pass]] draws form '" + std::string(formName(f)) + "'");
  for (std::size_t i = 0; i < t.params.size(); ++i)
    for (std::size_t j = 0; j < i; ++j)
      if (t.params[i].name == t.params[j].name) r.failAt(doc.source(), "parameter '" + t.params[i].name + "' is given twice");
}

}  // namespace

TechniqueInfo parseManifest(std::string_view text, const std::string& where) {
  toml::table doc;
  try {
    doc = toml::parse(text, where);
  } catch (const toml::parse_error& e) {
    throw UsageError(where + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const Reader r{where};
  r.onlyKeys(doc,
             {"name", "description", "order", "min_gl", "needs", "maps", "height_field", "shadow", "forms", "march",
              "param", "pass"},
             "technique.toml");
  TechniqueInfo t;
  t.name = r.text(doc, "name", true, "technique.toml");
  if (!lowerName(t.name))
    r.fail(*doc.get("name"), "name '" + t.name + "' must be 1 to 40 lower case letters, digits and '-'");
  t.description = r.text(doc, "description", true, "technique.toml");
  if (t.description.find_first_of("\r\n") != std::string::npos)
    r.fail(*doc.get("description"), "description must be one line");
  t.order = r.integer(doc, "order", 0, 1000000).value_or(1000);
  t.min_version = parseVersion(r, doc);
  const std::vector<std::string> needs = r.words(doc, "needs", {"tessellation", "vertex-texture-fetch"});
  t.needs_tessellation = std::find(needs.begin(), needs.end(), "tessellation") != needs.end();
  t.needs_vertex_texture_fetch = std::find(needs.begin(), needs.end(), "vertex-texture-fetch") != needs.end();
  t.maps = parseMaps(r, doc);
  t.height_field = r.flag(doc, "height_field");
  t.has_shadow = r.flag(doc, "shadow");
  if (const toml::node* m = doc.get("march")) {
    if (!m->is_table()) r.fail(*m, "march must be a table: [march] with steps = N");
    t.steps = parseMarch(r, *m->as_table());
  }
  if (doc.get("forms")) {
    t.forms = parseForms(r, doc, "forms");
    if (t.forms.empty()) r.fail(*doc.get("forms"), "forms is empty: name one, or leave the key out");
  }
  const auto tables = [&](std::string_view key, auto each) {
    const toml::node* n = doc.get(key);
    if (!n) return;
    if (!n->is_array_of_tables()) r.fail(*n, std::string(key) + " must be written [[" + std::string(key) + "]]");
    for (const toml::node& e : *n->as_array()) each(*e.as_table());
  };
  tables("param", [&](const toml::table& p) { t.params.push_back(parseParam(r, p)); });
  tables("pass", [&](const toml::table& p) { t.passes.push_back(parsePass(r, p, t.forms)); });
  checkWhole(r, doc, t);
  return t;
}

bool validTechniqueName(std::string_view name) {
  return lowerName(name);
}

std::string contentHash(const ShaderFiles& files) {
  // The folder's files and the common/ pieces it may include (the embedded ones, or those a
  // --shaders tree brought), all in name order: the same GLSL hashes alike however it was read.
  std::map<std::string_view, std::string_view> all;
  for (const auto& [name, text] : files.files) all.emplace(name, text);
  const bool own_common = std::any_of(files.files.begin(), files.files.end(),
                                      [](const auto& f) { return f.first.starts_with("common/"); });
  if (!own_common)
    for (const EmbeddedFile& f : embeddedShaderFiles())
      if (f.path.starts_with("common/")) all.emplace(f.path, f.text);
  Fnv1a h;
  for (const auto& [name, text] : all) {
    h.add(name);
    h.addByte(0);
    h.add(text);
    h.addByte(0xFF);
  }
  return h.hex();
}

namespace {

// Every stage and include resolved, each pass a program's worth of stages, and a march that
// writes its loops with the macros; assembled as the uniform form would be (pure, no GL).
void checkAgainstFiles(const TechniqueInfo& t, const std::string& where) {
  for (const PassSpec& pass : t.passes) {
    std::vector<GLenum> seen;
    for (const std::string& stage : pass.stages) {
      if (const std::string why = badFileName(stage); !why.empty() && !stage.starts_with("common/"))
        throw UsageError(where + ": stage " + why);
      const GLenum kind = stageOfName(stage);
      if (kind == 0 || kind == GL_COMPUTE_SHADER)
        throw UsageError(where + ": stage '" + stage + "' has no draw stage extension (.vert .tesc .tese .geom .frag)");
      if (std::find(seen.begin(), seen.end(), kind) != seen.end())
        throw UsageError(where + ": a pass names two stages of the kind of '" + stage + "'");
      seen.push_back(kind);
    }
    const auto has = [&](GLenum k) { return std::find(seen.begin(), seen.end(), k) != seen.end(); };
    if (!has(GL_VERTEX_SHADER) || !has(GL_FRAGMENT_SHADER))
      throw UsageError(where + ": a pass needs a .vert and a .frag stage (common/surface.vert is texbench's)");
    if (has(GL_TESS_EVALUATION_SHADER) != pass.patches)
      throw UsageError(where + (pass.patches ? ": a pass that draws patches needs a .tese stage"
                                             : ": a pass with a .tese stage draws patches: add patches = true"));
    if (pass.patches && t.min_version < GlVersion{4, 0})
      throw UsageError(where + ": tessellation needs GL 4.0: add min_gl = \"4.0\"");
  }
  // Every form's passes assembled, shadow on where it has one (pure, no GL): each include
  // resolved, and below, the march's macros found.
  std::string all;
  for (const Form form : t.forms) {
    TechniqueConfig c;
    c.form = form;
    c.linear_steps = t.steps.default_linear;
    c.binary_steps = t.steps.default_binary;
    c.shadow = t.has_shadow;
    for (const ParamSpec& p : t.params) c.params.push_back({p.name, p.default_value});
    for (const PassPlan& plan : planPasses(t, c))
      for (const std::string& stage : plan.stages) {
        const ShaderSource source = assembleShader(t.files.get(), stage, plan.defines);
        // A stage of a later GLSL than min_gl says would be drawn on a context that cannot build it.
        const int version = glslVersionOf(std::string_view(source.text).substr(0, source.text.find('\n')));
        const GlVersion needs{version / 100, version / 10 % 10};
        if (t.min_version < needs)
          throw UsageError(where + ": " + stage + " is GLSL " + std::to_string(version) + ", which needs GL " +
                           toString(needs) + ": set min_gl = \"" + toString(needs) + "\"");
        all += source.text;
      }
  }
  if (!t.marches()) return;
  // The macros' own #define lines do not count: a use is REPEAT_X( anywhere else.
  const auto uses = [&](std::string_view loop) {
    const std::string call = "REPEAT_" + std::string(loop) + "(";
    std::size_t pos = 0;
    while ((pos = all.find(call, pos)) != std::string::npos) {
      const std::size_t line = all.rfind('\n', pos);
      const std::string_view start(all.data() + (line == std::string::npos ? 0 : line + 1), pos - (line == std::string::npos ? 0 : line + 1));
      if (start.find("#define") == std::string_view::npos) return true;
      ++pos;
    }
    return false;
  };
  for (const std::string_view loop : {std::string_view("LINEAR"), std::string_view(t.steps.binary ? "BINARY" : "")}) {
    if (loop.empty() || uses(loop)) continue;
    throw UsageError(where + ": [march] declares " + (loop == "LINEAR" ? "a step count" : "binary_steps") +
                     " but no stage writes its loop as REPEAT_" + std::string(loop) +
                     "(body) (shaders/common/loops.glsl): without the macro its forms and --count-steps "
                     "cannot apply");
  }
}

}  // namespace

TechniqueInfo techniqueFromFiles(std::shared_ptr<const ShaderFiles> files) {
  const std::string where = files->label + "technique.toml";
  const auto manifest = files->files.find("technique.toml");
  if (manifest == files->files.end())
    throw UsageError(files->label + " has no technique.toml; 'texbench new-technique NAME --out DIR' writes a folder that has one");
  TechniqueInfo t = parseManifest(manifest->second, where);
  t.files = std::move(files);
  t.content_hash = contentHash(*t.files);
  checkAgainstFiles(t, where);
  return t;
}

namespace {

bool shaderFileName(const std::filesystem::path& p) {
  const std::string ext = p.extension().string();
  return p.filename() == "technique.toml" || ext == ".glsl" || stageOfName(p.filename().string()) != 0;
}

}  // namespace

std::shared_ptr<ShaderFiles> readShaderFolder(const std::string& folder, const std::string& label, ShaderFolder kind) {
  namespace fs = std::filesystem;
  const std::string what = kind == ShaderFolder::technique ? "technique folder" : "--shaders tree";
  std::error_code ec;
  const fs::file_status st = fs::symlink_status(folder, ec);
  if (ec || !fs::exists(st)) throw UsageError(what + " '" + folder + "' does not exist");
  if (!fs::is_directory(st))
    throw UsageError(what + " '" + folder + "' is a " + std::string(fileKind(st.type())) +
                     (kind == ShaderFolder::technique ? ", not a folder holding technique.toml" : ", not a folder"));
  if (kind == ShaderFolder::technique && !fs::exists(fs::symlink_status(fs::path(folder) / "technique.toml", ec)))
    throw UsageError("technique folder '" + folder +
                     "' has no technique.toml; 'texbench new-technique NAME --out DIR' writes a folder that has one");
  auto files = std::make_shared<ShaderFiles>();
  files->label = label;
  fs::recursive_directory_iterator it(folder, fs::directory_options::none, ec);
  if (ec) throw UsageError(what + " '" + folder + "' cannot be read: " + ec.message());
  for (; it != fs::recursive_directory_iterator(); it.increment(ec)) {
    // The entry's own name under the folder: fs::relative would follow a link to its target.
    const std::string name = it->path().lexically_relative(folder).generic_string();
    const bool hidden = it->path().filename().string().starts_with(".");
    if (it->is_directory(ec) && !it->is_symlink(ec)) {
      // A hidden folder (.git) or one nested deeper than a technique needs is not read at all.
      if (hidden || it.depth() >= kMaxShaderFolderDepth) it.disable_recursion_pending();
      continue;
    }
    if (hidden || !shaderFileName(it->path())) continue;  // an editor's lock file, a README: not read
    if (it->is_symlink(ec))
      throw UsageError(label + name + " is a symbolic link; a " + what + " holds plain files (nothing outside it is read)");
    if (files->files.size() == kMaxTechniqueFiles)
      throw UsageError(what + " '" + folder + "' holds more than " + std::to_string(kMaxTechniqueFiles) +
                       " GLSL files; keep a technique's own files in its folder");
    files->files.emplace(name, readInputFile(it->path().string(), kMaxTechniqueFileBytes));
  }
  // The iterator ends itself on an error: a folder it could not read is said, not skipped.
  if (ec) throw UsageError(what + " '" + folder + "' cannot be read: " + ec.message());
  return files;
}

TechniqueInfo loadTechniqueFolder(const std::string& folder, const ShaderFiles* common) {
  auto files = readShaderFolder(folder, folder.ends_with('/') ? folder : folder + "/");
  for (const auto& [name, text] : files->files)
    if (name.starts_with("common/"))
      throw UsageError(files->label + name + ": common/ names texbench's shared pieces; give the folder's own "
                       "files other names");
  if (common) {
    for (const auto& [name, text] : common->files) files->files.emplace("common/" + name, text);
    files->common_label = common->label;
  }
  TechniqueInfo t = techniqueFromFiles(std::move(files));
  t.folder = folder;
  return t;
}

}  // namespace texbench

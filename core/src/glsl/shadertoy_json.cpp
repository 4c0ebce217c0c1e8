#include "vislab/glsl/shadertoy_json.h"

#include <nlohmann/json.hpp>

#include "vislab/util/error.h"

namespace vislab::glsl {

using json = nlohmann::json;

namespace {
std::string text(const json& o, const char* key) {
  if (!o.is_object() || !o.contains(key)) return "";
  const json& v = o[key];
  return v.is_string() ? v.get<std::string>() : v.is_null() ? "" : v.dump();
}
bool flag(const json& o, const char* key, bool fallback) {
  if (!o.is_object() || !o.contains(key)) return fallback;
  const json& v = o[key];
  if (v.is_boolean()) return v.get<bool>();
  if (v.is_string()) return v.get<std::string>() == "true";
  return fallback;
}

ShadertoyInput inputFrom(const json& in) {
  ShadertoyInput i;
  i.channel = in.contains("channel") && in["channel"].is_number_integer() ? in["channel"].get<int>() : 0;
  i.ctype = text(in, "ctype");
  if (i.ctype.empty()) i.ctype = text(in, "type");  // older exports
  i.src = text(in, "src");
  if (i.src.empty()) i.src = text(in, "filepath");
  i.id = text(in, "id");
  const json& s = in.contains("sampler") ? in["sampler"] : json::object();
  if (const auto f = text(s, "filter"); !f.empty()) i.filter = f;
  if (const auto w = text(s, "wrap"); !w.empty()) i.wrap = w;
  i.vflip = flag(s, "vflip", true);
  i.srgb = flag(s, "srgb", false);
  return i;
}

ShadertoyPass passFrom(const json& p, const std::string& where) {
  if (!p.is_object()) throw Error(where, "a render pass is not an object");
  ShadertoyPass r;
  r.type = text(p, "type");
  r.name = text(p, "name");
  if (!p.contains("code") || !p["code"].is_string()) throw Error(where, "pass '" + r.name + "' has no code");
  r.code = p["code"].get<std::string>();
  if (p.contains("inputs") && p["inputs"].is_array())
    for (const auto& in : p["inputs"]) r.inputs.push_back(inputFrom(in));
  if (p.contains("outputs") && p["outputs"].is_array() && !p["outputs"].empty())
    r.outputId = text(p["outputs"][0], "id");
  if (r.type == "buffer") {
    const std::string& n = r.name;
    r.buffer = n.size() == 8 && n.rfind("Buffer ", 0) == 0 && n[7] >= 'A' && n[7] <= 'D'
                   ? n[7] - 'A'
                   : shadertoyBufferIndex(r.outputId, "");
    if (r.buffer < 0) throw Error(where, "buffer pass '" + n + "' is not Buffer A..D");
  }
  return r;
}

ShadertoyShader shaderFrom(const json& j, const std::string& name) {
  const json& s = j.contains("Shader") ? j["Shader"] : j;
  if (!s.is_object() || !s.contains("renderpass") || !s["renderpass"].is_array())
    throw Error(name, "not a ShaderToy export: no \"Shader\": {\"renderpass\": [...]}");
  ShadertoyShader out;
  const json& info = s.contains("info") ? s["info"] : json::object();
  out.id = text(info, "id");
  out.name = text(info, "name");
  out.author = text(info, "username");
  out.description = text(info, "description");
  const std::string where = name + (out.name.empty() ? "" : " ('" + out.name + "')");
  for (const auto& p : s["renderpass"]) out.passes.push_back(passFrom(p, where));
  if (!out.pass("image")) throw Error(where, "has no image pass");
  return out;
}
}  // namespace

const ShadertoyPass* ShadertoyShader::pass(const std::string& type) const {
  for (const auto& p : passes)
    if (p.type == type) return &p;
  return nullptr;
}

int shadertoyBufferIndex(const std::string& id, const std::string& src) {
  static const char* kIds[] = {"4dXGR8", "XsXGR8", "4sXGR8", "XdfGR8"};
  static const char* kNumeric[] = {"257", "258", "259", "260"};  // the ids of older exports
  for (int k = 0; k < 4; ++k)
    if (id == kIds[k] || id == kNumeric[k]) return k;
  for (int k = 0; k < 4; ++k)
    if (src.find("buffer0" + std::to_string(k) + ".png") != std::string::npos) return k;
  return -1;
}

std::vector<ShadertoyShader> parseShadertoyJson(const std::string& textIn, const std::string& name) {
  json j;
  try {
    j = json::parse(textIn);
  } catch (const json::exception& e) {
    throw Error(name, std::string("not JSON: ") + e.what());
  }
  if (j.is_object() && j.contains("Results") && j["Results"].is_array()) j = j["Results"];
  std::vector<ShadertoyShader> out;
  if (j.is_array()) {
    for (const auto& s : j) out.push_back(shaderFrom(s, name));
  } else {
    out.push_back(shaderFrom(j, name));
  }
  if (out.empty()) throw Error(name, "the list holds no shader");
  return out;
}

}  // namespace vislab::glsl

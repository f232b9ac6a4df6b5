#include "techniques/loop_defines.hpp"

#include <algorithm>
#include <cctype>

namespace texbench {

std::string loopUniform(const std::string& loop) {
  std::string lower = loop;
  std::transform(lower.begin(), lower.end(), lower.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return "u_steps_" + lower;
}

std::vector<ShaderDefine> loopDefines(const std::string& loop, Form form, int count) {
  const std::string repeat = "REPEAT_" + loop + "(B)";
  const std::string index = "i_" + loop;
  const auto forLoop = [&](const std::string& bound) {
    return "for (int " + index + " = 0; " + index + " < " + bound + "; ++" + index + ") { B }";
  };
  std::vector<ShaderDefine> out;
  switch (form) {
    case Form::unrolled: {
      std::string body = "do {";
      for (int i = 0; i < count; ++i) body += " B";
      out.push_back({repeat, body + " } while (false);"});
      out.push_back({"STEPS_" + loop, std::to_string(count)});
      break;
    }
    case Form::uniform: {
      const std::string u = loopUniform(loop);
      out.push_back({"LOOP_UNIFORM_" + loop, u});  // the shader declares `uniform int` for it
      out.push_back({repeat, forLoop(u)});
      out.push_back({"STEPS_" + loop, u});
      break;
    }
    case Form::dynamic: {
      const std::string v = "dynamic_steps_" + loopUniform(loop).substr(8);
      out.push_back({"DYNAMIC_MAX_" + loop, std::to_string(count)});
      out.push_back({"DYNAMIC_MIN_" + loop, std::to_string(std::max(1, count / 4))});
      out.push_back({repeat, forLoop(v)});
      out.push_back({"STEPS_" + loop, v});
      break;
    }
    default:  // const, and loops of techniques without forms
      out.push_back({repeat, forLoop(std::to_string(count))});
      out.push_back({"STEPS_" + loop, std::to_string(count)});
      break;
  }
  return out;
}

}  // namespace texbench

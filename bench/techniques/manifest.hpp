#pragma once
// A technique folder: technique.toml (the manifest: what TechniqueInfo says) beside its GLSL.
// Built-in techniques are folders too (shaders/techniques/<name>/, embedded), read by the same
// functions, so a user's technique may declare exactly what a built-in may. The manifest's every
// key is in docs/techniques.md, "Your own technique".
#include <memory>
#include <string>
#include <string_view>

#include "gl/shader_assembly.hpp"
#include "techniques/technique.hpp"

namespace texbench {

// The most a folder holds: what a technique's GLSL needs is a few files of a few KB.
inline constexpr std::size_t kMaxTechniqueFiles = 64;
inline constexpr std::size_t kMaxTechniqueFileBytes = std::size_t{1} << 20;  // 1 MiB

// The manifest's text as a TechniqueInfo, its stages not yet looked up (pure). `where` names the
// file in messages. Throws UsageError "where:line: what is wrong, what to do": a TOML syntax
// error, an unknown key, a value of the wrong type or out of its range, a parameter without a
// range, a form the technique cannot have, a pass that draws in no form the technique has.
TechniqueInfo parseManifest(std::string_view text, const std::string& where);

// A technique from its files (technique.toml among them): the manifest parsed, then checked
// against the files: every stage exists, every include resolves inside the folder or common/,
// a march uses the loop macros. Fills files, content_hash.
TechniqueInfo techniqueFromFiles(std::shared_ptr<const ShaderFiles> files);

// Reads a folder: its technique.toml and every GLSL file under it (plain files only; a symbolic
// link is refused, so nothing outside the folder is read), then as techniqueFromFiles. `folder`
// as given is kept for messages and reports. Throws UsageError naming the folder or the file.
// With `common`, that tree's common/ pieces go with it (--shaders DIR), in place of the embedded.
TechniqueInfo loadTechniqueFolder(const std::string& folder, const ShaderFiles* common = nullptr);

// Every GLSL file (and technique.toml) under `folder`, by relative name, as loadTechniqueFolder
// reads them (plain files only, bounded); `label` is put before names in messages, and `what`
// says what the folder is ("technique folder", "--shaders tree"). A technique folder without a
// technique.toml at its top is refused before anything under it is read (TEXBENCH_TECHNIQUES=/
// would walk the whole disk).
enum class ShaderFolder { technique, shaders_tree };
std::shared_ptr<ShaderFiles> readShaderFolder(const std::string& folder, const std::string& label,
                                              ShaderFolder kind = ShaderFolder::technique);

// Whether `name` may name a technique: 1 to 40 lower case letters, digits and '-' (it goes into
// config strings and file names).
bool validTechniqueName(std::string_view name);

// FNV-1a 64 over every file's name and text and the common/ pieces it may include, in name
// order, as 16 hex digits: a technique's version, recorded with its results.
std::string contentHash(const ShaderFiles& files);

}  // namespace texbench

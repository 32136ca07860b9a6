#pragma once
// Compiling MJCF text with MuJoCo 2.2.2 through its virtual file system (no temporary files).
// Low-level: most code wants sim::Model, which owns the result.
#include <mujoco/mujoco.h>

#include <string>

namespace mmmsim::models {

/// Compiles MJCF text; the caller owns the result (mj_deleteModel). Throws InputError
/// ("<source_name>: MuJoCo: <message>") when MuJoCo rejects the text. Compiler warnings
/// (mj_loadXML's message buffer on success and mju_user_warning) go to *warning if given.
/// Serialised by a mutex (MuJoCo's XML parser is not thread-safe).
mjModel* compileMjcf(const std::string& mjcf_text, const std::string& source_name, std::string* warning = nullptr);
/// The same for a file on disk (relative asset paths resolve against its folder).
mjModel* compileMjcfFile(const std::string& path, std::string* warning = nullptr);

}  // namespace mmmsim::models

// Loading MJCF models (files, text, and the rcmsim world template) with one-line errors.
#pragma once

#include <stdexcept>
#include <string>

#include "rcmsim/sim/mujoco_ptr.hpp"
#include "rcmsim/sim/world_config.hpp"

namespace rcmsim::sim {

/// Thrown for a missing, unreadable or malformed model, template or world. what() is one line
/// that names the file (or source) and the problem.
class WorldError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Installs process-wide MuJoCo handlers where none is installed yet: mju_user_error throws
/// WorldError("MuJoCo error: ...") instead of exiting the process, and mju_user_warning prints
/// one line to stderr instead of writing MUJOCO_LOG.TXT. Handlers already set (for instance by
/// a test fixture) are kept. Thread-safe and idempotent; the loaders call it.
void installMujocoHandlers();

/// Compiles the MJCF (or URDF) file at `path`. Compiler warnings, if any, go to *warning (one
/// line, empty when none) or, with warning == nullptr, to stderr. Throws WorldError.
MjModelPtr loadModelFromFile(const std::string& path, std::string* warning = nullptr);

/// Compiles MJCF text through an in-memory MuJoCo VFS; `source_name` names it in errors and
/// must end in ".xml". Files the text includes are looked up relative to the working directory.
/// Throws WorldError.
MjModelPtr loadModelFromString(const std::string& xml, const std::string& source_name,
                               std::string* warning = nullptr);

/// Reads a text file whole; throws WorldError naming the file when it cannot be read.
std::string readTextFile(const std::string& path);

/// Replaces every ${key} of the world template text with the value derived from `cfg` (after
/// cfg.validate()). Throws WorldError naming `template_name` for an unknown or unterminated
/// placeholder, std::invalid_argument for an invalid cfg.
std::string generateWorldXml(const std::string& template_text, const std::string& template_name,
                             const WorldConfig& cfg);

/// Reads the template at `template_path` (normally <model dir>/world.xml.in), applies `cfg`,
/// compiles it through the VFS and checks that the initial joint angles lie inside the joint
/// ranges. Throws WorldError (one line naming the template) or std::invalid_argument.
MjModelPtr loadWorld(const std::string& template_path, const WorldConfig& cfg,
                     std::string* warning = nullptr);

}  // namespace rcmsim::sim

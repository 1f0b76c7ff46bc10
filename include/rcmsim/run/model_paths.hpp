// Where the shipped models (arm.urdf, world.xml.in) are found at run time.
#pragma once

#include <string>

namespace rcmsim::run {

/// The models folder: $RCMSIM_MODEL_DIR when set; else the source tree's models/ (build tree
/// use); else <prefix>/share/rcmsim/models next to the installed executable. Throws
/// std::runtime_error when none holds arm.urdf.
std::string findModelDir();

}  // namespace rcmsim::run

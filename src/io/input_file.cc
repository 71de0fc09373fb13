#include "input_file.h"

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "terrapod/io/input_error.h"

namespace terrapod {

std::string ReadInputFile(const std::string& path) {
  if (std::filesystem::is_directory(path)) {
    throw InputError(path + ": cannot read the file: it is a directory");
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot open the file: " + std::strerror(errno));
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path + ": cannot read the file: " + std::strerror(errno));
  return text.str();
}

}  // namespace terrapod

#include "t2r/tools/output.hpp"

#include <filesystem>
#include <fstream>

namespace t2r::tools {

bool report(const domain::Diagnostics& ds, std::ostream& err) {
  err << domain::render(ds);
  return ds.has_errors();
}

bool write_output_file(const std::string& program, const std::string& path, const std::string& text, bool force,
                       std::ostream& err) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!force && fs::exists(path, ec)) {
    err << program << ": '" << path << "' exists; pass --force to replace it\n";
    return false;
  }
  // Write next to the target and rename, so an interrupted write never leaves a half file behind.
  std::string tmp = path + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out << text;
    out.flush();
    if (!out) {
      err << program << ": cannot write '" << path << "'\n";
      fs::remove(tmp, ec);
      return false;
    }
  }
  fs::rename(tmp, path, ec);
  if (ec) {
    err << program << ": cannot write '" << path << "': " << ec.message() << "\n";
    fs::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace t2r::tools

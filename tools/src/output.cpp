#include "t2r/tools/output.hpp"

#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <filesystem>

namespace t2r::tools {

bool report(const domain::Diagnostics& ds, std::ostream& err) {
  err << domain::render(ds);
  return ds.has_errors();
}

bool check_output_file(const std::string& program, const std::string& path, bool force, std::ostream& err) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!force && fs::exists(path, ec)) {
    err << program << ": '" << path << "' exists; pass --force to replace it\n";
    return false;
  }
  if (fs::is_directory(path, ec)) {
    err << program << ": cannot write '" << path << "': it is a directory\n";
    return false;
  }
  const fs::path folder = fs::path(path).parent_path();
  if (!folder.empty() && !fs::is_directory(folder, ec)) {
    err << program << ": cannot write '" << path << "': no folder '" << folder.string() << "'\n";
    return false;
  }
  return true;
}

bool write_output_file(const std::string& program, const std::string& path, const std::string& text, bool force,
                       std::ostream& err) {
  if (!check_output_file(program, path, force, err)) return false;
  // Write to a new file of our own beside the target and rename it over, so an interrupted write never leaves a
  // half file behind, and no other file of the user's is touched.
  std::string tmp = path + ".XXXXXX";
  const int fd = ::mkstemp(tmp.data());
  if (fd < 0) {
    err << program << ": cannot write '" << path << "': " << std::strerror(errno) << "\n";
    return false;
  }
  // mkstemp makes the file private; give it the mode any new file of the user's gets.
  const mode_t mask = ::umask(0);
  ::umask(mask);
  bool ok = ::fchmod(fd, 0666 & ~mask) == 0;
  for (std::size_t done = 0; ok && done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    ok = n > 0;
    if (ok) done += static_cast<std::size_t>(n);
  }
  const int saved = errno;
  ok = ::close(fd) == 0 && ok;
  std::error_code ec;
  if (ok) std::filesystem::rename(tmp, path, ec);
  if (!ok || ec) {
    err << program << ": cannot write '" << path << "': " << (ec ? ec.message() : std::string(std::strerror(saved)))
        << "\n";
    std::filesystem::remove(tmp, ec);
    return false;
  }
  return true;
}

}  // namespace t2r::tools

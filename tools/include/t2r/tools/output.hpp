// Shared output helpers of the subcommands: diagnostics to stderr, refusing to overwrite files.
#pragma once

#include <iostream>
#include <string>

#include "t2r/domain/diagnostic.hpp"

namespace t2r::tools {

// Prints every diagnostic (errors and warnings) to err; returns true if there were errors.
bool report(const domain::Diagnostics& ds, std::ostream& err = std::cerr);

// Whether text could be written to path: it must not exist unless force, and its folder must exist. Prints the
// reason and returns false. Commands that work a while call it before the work, so a refusal loses no result.
bool check_output_file(const std::string& program, const std::string& path, bool force, std::ostream& err = std::cerr);

// Writes text to path; refuses to replace an existing file unless force. Prints the reason and returns false.
bool write_output_file(const std::string& program, const std::string& path, const std::string& text, bool force,
                       std::ostream& err = std::cerr);

}  // namespace t2r::tools

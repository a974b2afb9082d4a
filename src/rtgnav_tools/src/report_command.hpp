#pragma once

#include <string>

namespace rtgnav_tools {
// `rtgnav report DIR`: the plots of a mission's --out directory, drawn by the installed
// rtgnav_report.py on /usr/bin/python3 (Debian's matplotlib). Returns its exit code.
int report_command(const std::string& out_dir, const std::string& script = "");  // "": the installed one
}  // namespace rtgnav_tools

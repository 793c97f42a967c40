#pragma once
// A page printed to PDF by headless Chromium (Debian's chromium, run as a child process).

#include <string>

namespace wearplace::pdf {

// Prints `html_file` to `pdf_file`; InputError when no Chromium is installed, OutputError when printing fails.
void print_pdf(const std::string& html_file, const std::string& pdf_file);

}  // namespace wearplace::pdf

#include "pdf/print_pdf.hpp"

#include <cstdlib>

#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <vector>

#include <fmt/format.h>

#include "core/error.hpp"

namespace wearplace::pdf {

namespace fs = std::filesystem;

void print_pdf(const std::string& html_file, const std::string& pdf_file) {
  std::string browser;
  // WEARPLACE_CHROMIUM names the browser to use; else the first Chromium found
  if (const char* chosen = std::getenv("WEARPLACE_CHROMIUM"); chosen && *chosen) {
    if (access(chosen, X_OK) != 0)
      throw InputError(fmt::format("WEARPLACE_CHROMIUM={} is not an executable", chosen), "give the path of a Chromium binary, or unset it");
    browser = chosen;
  }
  for (const char* name : {"chromium", "chromium-browser", "google-chrome"})
    for (const char* dir : {"/usr/bin", "/usr/local/bin", "/snap/bin"})
      if (browser.empty() && access((fs::path(dir) / name).c_str(), X_OK) == 0) browser = (fs::path(dir) / name).string();
  if (browser.empty())
    throw InputError("--pdf needs Chromium, which is not installed", "install it (Debian: apt install chromium) or leave out --pdf; index.html is written");
  char dir_template[] = "/tmp/wearplace-chromium-XXXXXX";
  const char* profile = mkdtemp(dir_template);
  if (!profile) throw OutputError("cannot make a temporary profile folder for Chromium");
  const std::string url = "file://" + fs::absolute(html_file).string();
  const std::vector<std::string> args = {browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-background-networking", "--no-first-run",
                                         "--user-data-dir=" + std::string(profile), "--no-pdf-header-footer", "--print-to-pdf=" + fs::absolute(pdf_file).string(), url};
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  std::fflush(nullptr);  // else the child would write the parent's buffered output a second time
  const pid_t pid = fork();
  if (pid == 0) {
    const int null = open("/dev/null", O_WRONLY);
    if (null < 0 || dup2(null, 1) < 0 || dup2(null, 2) < 0) _exit(127);
    execv(browser.c_str(), argv.data());
    _exit(127);
  }
  int status = 0;
  if (pid > 0) waitpid(pid, &status, 0);
  std::error_code ec;
  fs::remove_all(profile, ec);
  if (pid < 0 || !WIFEXITED(status) || WEXITSTATUS(status) != 0 || !fs::exists(pdf_file) || fs::file_size(pdf_file) == 0)
    throw OutputError(fmt::format("Chromium ({}) could not print '{}' to PDF; index.html is written: open it and print from a browser", browser, html_file));
}

}  // namespace wearplace::pdf

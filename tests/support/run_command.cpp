#include "run_command.hpp"

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace divepilot::test {
namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::string shell_quote(const std::string& word) {
  std::string q = "'";
  for (char c : word) {
    if (c == '\'') {
      q += "'\\''";
    } else {
      q += c;
    }
  }
  return q + "'";
}

std::string make_temp_dir() {
  const char* base = std::getenv("TMPDIR");
  std::string templ = std::string(base != nullptr && *base != '\0' ? base : "/tmp") + "/divepilot-test.XXXXXX";
  if (mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed for " + templ);
  return templ;
}

void remove_tree(const std::string& path) { std::filesystem::remove_all(path); }

CommandResult run_command(const std::string& command) {
  const std::string dir = make_temp_dir();
  const std::string out = dir + "/out";
  const std::string err = dir + "/err";
  const std::string line = "( " + command + " ) </dev/null >" + shell_quote(out) + " 2>" + shell_quote(err);
  const int raw = std::system(line.c_str());
  CommandResult r;
  if (raw != -1 && WIFEXITED(raw)) r.exit_status = WEXITSTATUS(raw);
  r.out = slurp(out);
  r.err = slurp(err);
  remove_tree(dir);
  return r;
}

}  // namespace divepilot::test

#pragma once
// Run a shell command from a test and capture what it printed and how it ended.
#include <string>

namespace divepilot::test {

struct CommandResult {
  int exit_status = -1;  // the command's exit status; -1 if it did not exit normally
  std::string out;       // its standard output
  std::string err;       // its standard error
};

/// Runs `/bin/sh -c command` with stdout and stderr captured separately (stdin is /dev/null).
CommandResult run_command(const std::string& command);

/// A fresh directory under $TMPDIR (or /tmp), removed by the caller with remove_tree().
std::string make_temp_dir();
void remove_tree(const std::string& path);

/// The command line quoted for /bin/sh: 'it'\''s' style.
std::string shell_quote(const std::string& word);

}  // namespace divepilot::test

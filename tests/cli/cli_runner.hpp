#pragma once
// Runs the fdibench binary as a user does (for the CLI tests): exit code, stdout, stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "test_support.hpp"

namespace fdi::test {

struct CliResult {
  int exit_code = -1;  // -1: did not exit normally
  std::string out, err;
};

inline std::string shell_quote(const std::string& s) {
  std::string q = "'";
  for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return q + "'";
}

inline std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Runs the shell command `cmd` (stderr to `err_file`): exit code, stdout, and that file's text.
inline CliResult run_shell(std::string cmd, const std::filesystem::path& err_file) {
  cmd += " 2>" + shell_quote(err_file.string());
  CliResult r;
  FILE* pipe = ::popen(cmd.c_str(), "r");
  if (!pipe) return r;
  char buf[4096];
  std::size_t n = 0;
  while ((n = std::fread(buf, 1, sizeof buf, pipe)) > 0) r.out.append(buf, n);
  const int status = ::pclose(pipe);
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.err = file_text(err_file);
  return r;
}

// fdibench with `args`; stderr goes through `err_file` (any scratch path).
inline CliResult run_fdibench(const std::vector<std::string>& args, const std::filesystem::path& err_file) {
  std::string cmd = shell_quote(fdibench_binary());
  for (const auto& a : args) cmd += ' ' + shell_quote(a);
  return run_shell(cmd, err_file);
}

// The same with `env`, a list of NAME=value set for this run only.
inline CliResult run_fdibench_with_env(const std::vector<std::string>& env, const std::vector<std::string>& args,
                                       const std::filesystem::path& err_file) {
  std::string cmd = "env";
  for (const auto& e : env) cmd += ' ' + shell_quote(e);
  cmd += ' ' + shell_quote(fdibench_binary());
  for (const auto& a : args) cmd += ' ' + shell_quote(a);
  return run_shell(cmd, err_file);
}

}  // namespace fdi::test

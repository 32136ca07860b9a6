#pragma once
// Runs the built mmmsim binary with a shell command line and captures stdout, stderr, exit code.
#include <sys/wait.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <unistd.h>

namespace mmmsim::test {

/// A fresh temporary directory for one test, removed with everything in it at scope exit.
/// `dir / "name"` and `dir.file("name")` give a path inside it as a string.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& tag = "mmmsim_test") {
    static std::mt19937_64 rng(std::random_device{}());
    path = std::filesystem::temp_directory_path() / (tag + "_" + std::to_string(::getpid()) + "_" + std::to_string(rng()));
    std::filesystem::create_directories(path);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  ~TempDir() { std::filesystem::remove_all(path); }
  std::string file(const std::string& name) const { return (path / name).string(); }
  std::string operator/(const std::string& name) const { return file(name); }
};

struct CliResult {
  int exit_code = -1;
  std::string out, err;
};

inline CliResult runCli(const std::string& args) {
  namespace fs = std::filesystem;
  static std::mt19937_64 rng(std::random_device{}());
  const fs::path dir = fs::temp_directory_path();
  const std::string tag = std::to_string(rng());
  const fs::path out = dir / ("mmmsim_cli_" + tag + ".out"), err = dir / ("mmmsim_cli_" + tag + ".err");
  const std::string cmd = std::string(MMMSIM_CLI) + " " + args + " >" + out.string() + " 2>" + err.string();
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  auto slurp = [](const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
  };
  r.out = slurp(out);
  r.err = slurp(err);
  fs::remove(out);
  fs::remove(err);
  return r;
}

}  // namespace mmmsim::test

#pragma once
// Runs the fibtree program (FIBTREE_CLI_PATH) with arguments and collects its exit code and output.
#include <array>
#include <chrono>
#include <cstdio>
#include <string>
#include <sys/wait.h>

namespace fibtree::testing {

struct CliRun {
  int exit_code = -1;
  std::string output;   // stdout and stderr together
  double wall_s = 0.0;  // from starting the shell to the program's exit
};

inline CliRun runCli(const std::string& args) {
  const std::string command = std::string(FIBTREE_CLI_PATH) + " " + args + " 2>&1";
  CliRun run;
  const auto t0 = std::chrono::steady_clock::now();
  FILE* pipe = popen(command.c_str(), "r");
  if (!pipe) return run;
  std::array<char, 4096> buffer{};
  while (fgets(buffer.data(), buffer.size(), pipe)) run.output += buffer.data();
  const int status = pclose(pipe);
  run.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  run.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return run;
}

}  // namespace fibtree::testing

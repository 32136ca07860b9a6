// mmmsim: a thin command-line layer over the libraries. Each subcommand is in cli/cmd_*.cpp.
#include <iostream>
#include <memory>

#include "command.hpp"
#include "mmmsim/core/error.hpp"
#include "registered_commands.hpp"

namespace mmmsim::cli {
namespace {
std::function<int()> g_selected;
}

void addCommand(CLI::App&, CLI::App* sub, std::function<int()> run) {
  sub->callback([sub, run = std::move(run)] {
    g_selected = run;
    (void)sub;
  });
}

}  // namespace mmmsim::cli

int main(int argc, char** argv) {
  using namespace mmmsim;
  CLI::App app{"mmmsim: the Master Motor Map made physically checkable (MuJoCo 2.2.2)", "mmmsim"};
  app.set_version_flag("--version", std::string("mmmsim ") + MMMSIM_VERSION);
  app.require_subcommand(1);
  cli::registerAll(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    app.exit(e);
    return 2;
  }
  if (!cli::g_selected) return 2;
  try {
    return cli::g_selected();
  } catch (const InputError& e) {
    std::cerr << "mmmsim: input error: " << e.what() << "\n";
  } catch (const UsageError& e) {
    std::cerr << "mmmsim: usage error: " << e.what() << "\n";
  } catch (const std::exception& e) {
    std::cerr << "mmmsim: error: " << e.what() << "\n";
  }
  return 2;
}

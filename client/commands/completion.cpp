// mimic completion bash: a bash completion script made by walking the command tree itself, so
// it never lags behind the commands. Subcommand names complete where a subcommand may come,
// options (the command's and, as they fall through, its parents') after a '-', and files
// everywhere else (complete -o default).
#include <cstdio>
#include <set>

#include "client/commands/commands.hpp"

namespace mimic::cli {
namespace {

struct Node {
  std::string path;  // " demos show": the subcommand names after `mimic`
  std::set<std::string> words;
};

void walk(const CLI::App* app, const std::string& path, std::set<std::string> inherited, std::vector<Node>& out) {
  for (const CLI::Option* opt : app->get_options()) {
    for (const std::string& name : opt->get_lnames()) inherited.insert("--" + name);
    for (const std::string& name : opt->get_snames()) inherited.insert("-" + name);
  }
  Node node{path, inherited};
  const auto subs = app->get_subcommands([](const CLI::App*) { return true; });
  for (const CLI::App* sub : subs) node.words.insert(sub->get_name());
  out.push_back(node);
  for (const CLI::App* sub : subs) walk(sub, path + " " + sub->get_name(), inherited, out);
}

std::string join(const std::set<std::string>& words) {
  std::string s;
  for (const std::string& w : words) s += (s.empty() ? "" : " ") + w;
  return s;
}

std::string bash_script(const CLI::App& root) {
  std::vector<Node> nodes;
  walk(&root, "", {}, nodes);
  std::string paths, cases;
  for (const Node& n : nodes) {
    if (!n.path.empty()) paths += "      \"" + n.path + "\") path=\"$path $w\" ;;\n";
    cases += "    \"" + n.path + "\") words=\"" + join(n.words) + "\" ;;\n";
  }
  return "# bash completion for mimic (made by `mimic completion bash`)\n"
         "_mimic() {\n"
         "  local cur=${COMP_WORDS[COMP_CWORD]} path=\"\" words=\"\" w i\n"
         "  for ((i = 1; i < COMP_CWORD; i++)); do\n"
         "    w=${COMP_WORDS[i]}\n"
         "    case \"$path $w\" in\n" +
         paths +
         "    esac\n"
         "  done\n"
         "  case \"$path\" in\n" +
         cases +
         "  esac\n"
         "  local options=\"\" commands=\"\"\n"
         "  for w in $words; do [[ $w == -* ]] && options+=\" $w\" || commands+=\" $w\"; done\n"
         "  if [[ $cur == -* ]]; then\n"
         "    COMPREPLY=($(compgen -W \"$options\" -- \"$cur\"))\n"
         "  else\n"
         "    COMPREPLY=($(compgen -W \"$commands\" -- \"$cur\"))\n"
         "  fi\n"
         "}\n"
         "complete -o default -F _mimic mimic\n";
}

}  // namespace

void add_completion(CLI::App& app) {
  auto shell = std::make_shared<std::string>();
  CLI::App* cmd = app.add_subcommand("completion", "Print a shell completion script: source <(mimic completion bash)");
  cmd->add_option("shell", *shell, "bash (the only one so far)")->required()->check(CLI::IsMember({"bash"}));
  // The callback owns `shell`: the option writes into it while the command line is parsed.
  cmd->callback([shell, &app] {
    if (*shell == "bash") std::fputs(bash_script(app).c_str(), stdout);
  });
}

}  // namespace mimic::cli

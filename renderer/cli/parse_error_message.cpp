#include <ndrender/cli/parse_error_message.h>
#include <ndrender/core/error.h>
#include <ndrender/core/nearest_name.h>

#include <vector>

namespace ndr::cli {
namespace {

// The innermost command given on the line (the root app when none was).
CLI::App* innermost(CLI::App& app) {
  CLI::App* at = &app;
  while (!at->get_subcommands().empty()) at = at->get_subcommands().front();
  return at;
}

std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) out += (i ? ", " : "") + names[i];
  return out;
}

}  // namespace

std::string parse_error_message(CLI::App& app, const CLI::ParseError& error) {
  CLI::App* at = innermost(app);
  const bool missing_command = dynamic_cast<const CLI::RequiredError*>(&error) &&
                               at->get_require_subcommand_min() > 0 &&
                               at->get_subcommands().empty();
  if (!missing_command) return error.what();
  std::vector<std::string> names;
  for (const CLI::App* sub : at->get_subcommands([](CLI::App*) { return true; }))
    names.push_back(sub->get_name());
  // The words left over: the command's own, or, as CLI11 passes them up (fallthrough), the root's.
  std::vector<std::string> rest = at->remaining();
  if (rest.empty()) rest = app.remaining(true);
  const std::string choices = "expected one of " + joined(names);
  if (rest.empty() || (!rest.front().empty() && rest.front()[0] == '-'))
    return (at == &app ? std::string("a command is required")
                       : at->get_name() + " needs a command") +
           "; " + choices;
  const std::string& word = rest.front();
  const auto nearest = word.size() <= 64 ? nearest_name(word, names) : std::nullopt;
  return "unknown command \"" + printable(word) + "\"" +
         (nearest ? " (did you mean \"" + *nearest + "\"?)" : "") + "; " + choices;
}

void check_no_empty_values(CLI::App& app) {
  for (CLI::App* at = &app;;) {
    for (const CLI::Option* option : at->get_options()) {
      if (option->count() == 0 || option->get_type_size_max() == 0) continue;  // flags: no value
      for (const std::string& value : option->results()) {
        if (!value.empty()) continue;
        const std::string name = option->get_name();
        const std::string what = option->get_description();
        throw CLI::ValidationError(name + " is empty; expected a value" +
                                   (what.empty() ? "" : " (" + printable(what) + ")"));
      }
    }
    if (at->get_subcommands().empty()) return;
    at = at->get_subcommands().front();
  }
}

}  // namespace ndr::cli

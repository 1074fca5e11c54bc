#include "ocplab/app/arguments.h"

#include <algorithm>
#include <sstream>

#include "ocplab/core/error.h"

namespace ocplab::cli {
namespace {

const OptionSpec* FindOption(const CommandSpec& command, const std::string& name) {
  for (const OptionSpec& option : command.options) {
    if (option.name == name) return &option;
  }
  return nullptr;
}

std::string OptionNames(const CommandSpec& command) {
  std::string names;
  for (const OptionSpec& option : command.options) {
    names += (names.empty() ? "" : ", ") + option.name;
  }
  return names.empty() ? "none" : names + ", --help";
}

/// A word that is an option rather than a value: "--x", or "-" and a letter ("-h").
bool LooksLikeOption(const std::string& word) {
  if (word.starts_with("--")) return word.size() > 2;
  return word.size() >= 2 && word[0] == '-' &&
         ((word[1] >= 'a' && word[1] <= 'z') || (word[1] >= 'A' && word[1] <= 'Z'));
}

}  // namespace

std::optional<std::string> ParsedArguments::Value(const std::string& option) const {
  const auto found = values_.find(option);
  if (found == values_.end() || found->second.empty()) return std::nullopt;
  return found->second.back();
}

std::vector<std::string> ParsedArguments::Values(const std::string& option) const {
  const auto found = values_.find(option);
  return found == values_.end() ? std::vector<std::string>{} : found->second;
}

ParsedArguments ParseArguments(const CommandSpec& command, std::span<const std::string> words) {
  ParsedArguments parsed;
  const std::string where = "`ocplab " + command.name + "`";
  for (size_t k = 0; k < words.size(); ++k) {
    const std::string& word = words[k];
    if (word == "--help" || word == "-h") {
      parsed.help_ = true;
      continue;
    }
    if (!LooksLikeOption(word)) {
      if (parsed.positionals_.size() >= command.positionals.size()) {
        std::string expected = "no further argument; " + where + " takes ";
        if (command.positionals.empty()) {
          expected += "options only";
        } else {
          for (size_t i = 0; i < command.positionals.size(); ++i) {
            expected += (i > 0 ? ", " : "") + command.positionals[i].name;
          }
          expected += " and options";
        }
        throw InvalidInput("argument", word, expected);
      }
      parsed.positionals_.push_back(word);
      continue;
    }
    const size_t equals = word.find('=');
    const std::string name = word.substr(0, equals);
    const OptionSpec* option = FindOption(command, name);
    if (!option)
      throw InvalidInput("option", word,
                         "one of the options of " + where + ": " + OptionNames(command));
    std::vector<std::string>& values = parsed.values_[name];
    if (!values.empty() && !option->repeatable) {
      throw InvalidInput(name, word, "the option once (it is given more than once)");
    }
    if (option->value_name.empty()) {
      if (equals != std::string::npos) {
        throw InvalidInput(name, word.substr(equals + 1), "no value (" + name + " is a flag)");
      }
      values.push_back("");
      continue;
    }
    if (equals != std::string::npos) {
      values.push_back(word.substr(equals + 1));
      continue;
    }
    const std::string wanted = "a value " + option->value_name + " after " + name;
    if (k + 1 >= words.size()) throw InvalidInput(name, "", wanted + "; none is given");
    if (LooksLikeOption(words[k + 1])) {
      throw InvalidInput(name, words[k + 1], wanted + ", not the option " + words[k + 1]);
    }
    values.push_back(words[++k]);
  }
  if (!parsed.help_) {
    for (size_t i = parsed.positionals_.size(); i < command.positionals.size(); ++i) {
      if (command.positionals[i].required) {
        throw InvalidInput(command.positionals[i].name, "",
                           "a " + command.positionals[i].name + " for " + where + " (" +
                               command.positionals[i].help + ")");
      }
    }
  }
  return parsed;
}

std::string CommandHelp(const CommandSpec& command) {
  std::ostringstream text;
  text << "ocplab " << command.name;
  for (const PositionalSpec& positional : command.positionals) {
    text << (positional.required ? " " + positional.name : " [" + positional.name + "]");
  }
  text << " [options]\n  " << command.summary << "\n";
  if (!command.positionals.empty()) text << "\narguments:\n";
  for (const PositionalSpec& positional : command.positionals) {
    text << "  " << positional.name << "\n      " << positional.help << "\n";
  }
  text << "\noptions:\n";
  for (const OptionSpec& option : command.options) {
    text << "  " << option.name << (option.value_name.empty() ? "" : " " + option.value_name)
         << (option.repeatable ? " (repeatable)" : "") << "\n      " << option.help;
    if (!option.default_text.empty()) text << " [default " << option.default_text << "]";
    text << "\n";
  }
  text << "  --help, -h\n      this text\n";
  return text.str();
}

std::vector<std::string> CommandWords(const CommandSpec& command, const ParsedArguments& arguments,
                                      const std::set<std::string>& left_out) {
  std::vector<std::string> words = arguments.positionals();
  for (const OptionSpec& option : command.options) {
    if (left_out.count(option.name) || !arguments.Has(option.name)) continue;
    if (option.value_name.empty()) {
      words.push_back(option.name);
      continue;
    }
    for (const std::string& value : arguments.Values(option.name)) {
      words.push_back(option.name);
      words.push_back(value);
    }
  }
  return words;
}

}  // namespace ocplab::cli

#include "plugin_docs.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

namespace bedload::app {

namespace {

std::string cell(std::string text) {
  for (std::size_t at = text.find('|'); at != std::string::npos; at = text.find('|', at + 2)) text.replace(at, 1, "\\|");
  return text;
}

std::string meaning(const ParamSpec& spec) {
  std::string text = spec.doc;
  if (spec.reference_kind) text += " (a " + toString(*spec.reference_kind) + " component)";
  if (!spec.scene_constant.empty()) text += "; scene constant `" + spec.scene_constant + "`, from `physics:`";
  return cell(text);
}

std::string defaultText(const ParamValue& value) {
  if (const auto* number = std::get_if<double>(&value)) return fmt::format("{:.6g}", *number);
  return formatValue(value);
}

std::string table(const TypeInfo& info) {
  std::ostringstream out;
  out << "`" << toString(info.kind) << "` type `" << info.name << "`: " << cell(info.params.doc()) << "\n\n";
  if (info.params.specs().empty()) return out.str() + "No parameters.\n";
  out << "| parameter | type | default | unit | range | meaning |\n| --- | --- | --- | --- | --- | --- |\n";
  for (const auto& spec : info.params.specs()) {
    const std::string fallback = spec.required() ? "required" : "optional";
    out << "| `" << spec.name << "` | " << toString(spec.type) << " | "
        << (spec.default_value ? cell(defaultText(*spec.default_value)) : fallback) << " | " << spec.unit << " | "
        << cell(spec.rangeText()) << " | " << meaning(spec) << " |\n";
  }
  return out.str();
}

// The README with its generated block replaced (or appended).
std::string withTables(const std::string& readme, const std::string& tables) {
  const std::string block = std::string(kGeneratedBegin) + "\n" + tables + kGeneratedEnd + "\n";
  const auto begin = readme.find(kGeneratedBegin);
  const auto end = readme.find(kGeneratedEnd);
  if (begin == std::string::npos || end == std::string::npos || end < begin)
    return readme + (readme.empty() || readme.back() == '\n' ? "\n" : "\n\n") + "## Parameters\n\n" + block;
  const auto after = readme.find('\n', end);
  return readme.substr(0, begin) + block + (after == std::string::npos ? "" : readme.substr(after + 1));
}

}  // namespace

std::string parameterTables(const Registry& registry, const std::string& plugin) {
  std::string tables;
  for (const auto* info : registry.all())
    if (info->plugin == plugin) tables += (tables.empty() ? "" : "\n") + table(*info);
  return tables;
}

int writePluginDocs(const Registry& registry, const std::filesystem::path& plugins_dir) {
  int changed = 0;
  for (const auto& plugin : registry.plugins()) {
    const auto file = plugins_dir / plugin.name / "README.md";
    if (!std::filesystem::exists(file)) continue;  // a plugin from elsewhere
    std::ifstream in(file);
    std::stringstream text;
    text << in.rdbuf();
    const std::string updated = withTables(text.str(), parameterTables(registry, plugin.name));
    if (updated == text.str()) continue;
    std::ofstream(file) << updated;
    ++changed;
  }
  return changed;
}

}  // namespace bedload::app

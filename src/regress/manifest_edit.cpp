// EditManifest (manifest.h): a line editor of a manifest's text that replaces only what an
// update changes (one environment's table and baselines).

#include <algorithm>
#include <string>
#include <string_view>
#include <vector>

#include "regress/manifest.h"

namespace gyrophase::regress {
namespace {

std::string_view Trimmed(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// A section of the text: its header line ([..] or [[..]]) and the lines up to the next one.
struct Section {
  std::string header;              // trimmed header line; "" for the lines before the first header
  std::size_t begin = 0, end = 0;  // [begin, end) line indices, the header included
};

std::vector<Section> Sections(const std::vector<std::string>& lines) {
  std::vector<Section> sections{{"", 0, 0}};
  int depth = 0;  // open '[' of multi-line arrays (strings do not hold brackets in manifests)
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view t = Trimmed(lines[i]);
    if (depth == 0 && !t.empty() && t.front() == '[') {
      sections.back().end = i;
      sections.push_back({std::string(t), i, i});
      continue;
    }
    bool quoted = false;
    for (char c : t) {
      if (c == '"') quoted = !quoted;
      if (quoted) continue;
      if (c == '#') break;
      if (c == '[') ++depth;
      if (c == ']') depth = std::max(0, depth - 1);
    }
  }
  sections.back().end = lines.size();
  return sections;
}

// The value of `key = "value"` among the section's lines ("" when absent).
std::string StringValue(const std::vector<std::string>& lines, const Section& s,
                        std::string_view key) {
  for (std::size_t i = s.begin + 1; i < s.end; ++i) {
    std::string_view t = Trimmed(lines[i]);
    if (t.substr(0, key.size()) != key) continue;
    t.remove_prefix(key.size());
    t = Trimmed(t);
    if (t.empty() || t.front() != '=') continue;
    t = Trimmed(t.substr(1));
    if (t.size() < 2 || t.front() != '"') continue;
    const std::size_t close = t.find('"', 1);
    if (close == std::string_view::npos) continue;
    return std::string(t.substr(1, close - 1));
  }
  return "";
}

// The last line of a section that is neither blank nor a comment, plus one (the section's
// own content; trailing comments belong to what follows).
std::size_t ContentEnd(const std::vector<std::string>& lines, const Section& s) {
  std::size_t end = s.end;
  while (end > s.begin + 1) {
    const std::string_view t = Trimmed(lines[end - 1]);
    if (!t.empty() && t.front() != '#') break;
    --end;
  }
  return end;
}

std::vector<std::string> Lines(const std::string& text) {
  std::vector<std::string> out;
  std::size_t begin = 0;
  while (begin <= text.size()) {
    const std::size_t nl = text.find('\n', begin);
    if (nl == std::string::npos) {
      if (begin < text.size()) out.push_back(text.substr(begin));
      break;
    }
    out.push_back(text.substr(begin, nl - begin));
    begin = nl + 1;
  }
  return out;
}

std::vector<std::string> BlockLines(const std::string& block) { return Lines(block); }

}  // namespace

std::string EditManifest(const std::string& original, const Manifest& updated,
                         const std::string& environment_key) {
  std::vector<std::string> lines = Lines(original);
  // Edits as (position, lines removed, lines inserted), applied from the last to the first.
  struct Edit {
    std::size_t at, remove;
    std::vector<std::string> insert;
  };
  std::vector<Edit> edits;
  const std::vector<Section> sections = Sections(lines);
  const std::string env_header = "[environments." + std::string("\"") + environment_key + "\"]";

  // The environment's table.
  const Environment* environment = updated.FindEnvironment(environment_key);
  if (environment) {
    const auto existing = std::find_if(sections.begin(), sections.end(),
                                       [&](const Section& s) { return s.header == env_header; });
    std::vector<std::string> table = BlockLines(FormatEnvironment(*environment));
    if (existing != sections.end()) {
      edits.push_back({existing->begin, ContentEnd(lines, *existing) - existing->begin, table});
    } else {
      std::size_t at = 0;
      const Section* last_env = nullptr;
      const Section* first_case = nullptr;
      for (const Section& s : sections) {
        if (s.header.rfind("[environments.", 0) == 0) last_env = &s;
        if (!first_case && s.header == "[[case]]") first_case = &s;
      }
      if (last_env) {
        at = ContentEnd(lines, *last_env);
        table.insert(table.begin(), "");
      } else if (first_case) {
        at = first_case->begin;
        table.push_back("");
      } else {
        at = lines.size();
        table.insert(table.begin(), "");
      }
      edits.push_back({at, 0, table});
    }
  }

  // Each case's baseline for the environment.
  for (std::size_t si = 0; si < sections.size(); ++si) {
    if (sections[si].header != "[[case]]") continue;
    const std::string name = StringValue(lines, sections[si], "name");
    const auto c = std::find_if(updated.cases.begin(), updated.cases.end(),
                                [&](const Case& k) { return k.name == name; });
    if (c == updated.cases.end()) continue;
    const Baseline* baseline = c->FindBaseline(environment_key);
    if (!baseline) continue;
    std::size_t last = si;  // the case's last section (itself or a baseline)
    bool replaced = false;
    for (std::size_t k = si + 1; k < sections.size() && sections[k].header == "[[case.baseline]]";
         ++k) {
      last = k;
      if (StringValue(lines, sections[k], "environment") == environment_key) {
        edits.push_back({sections[k].begin, ContentEnd(lines, sections[k]) - sections[k].begin,
                         BlockLines(FormatBaseline(*baseline))});
        replaced = true;
      }
    }
    if (!replaced) {
      std::vector<std::string> block = BlockLines(FormatBaseline(*baseline));
      block.insert(block.begin(), "");
      edits.push_back({ContentEnd(lines, sections[last]), 0, block});
    }
  }

  std::stable_sort(edits.begin(), edits.end(),
                   [](const Edit& a, const Edit& b) { return a.at > b.at; });
  for (const Edit& e : edits) {
    lines.erase(lines.begin() + static_cast<std::ptrdiff_t>(e.at),
                lines.begin() + static_cast<std::ptrdiff_t>(e.at + e.remove));
    lines.insert(lines.begin() + static_cast<std::ptrdiff_t>(e.at), e.insert.begin(),
                 e.insert.end());
  }
  std::string out;
  for (const std::string& l : lines) out += l + "\n";
  return out;
}

}  // namespace gyrophase::regress

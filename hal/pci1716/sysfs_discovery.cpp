#include "pci1716/sysfs_discovery.hpp"

#include <algorithm>
#include <charconv>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <system_error>

#include "pci1716/registers.hpp"

namespace rig::pci1716 {
namespace {

namespace fs = std::filesystem;

// One "0x..." hexadecimal field, the whole of `text`.
bool parse_hex(std::string_view text, std::uint64_t& value) {
  if (text.size() < 3 || text[0] != '0' || (text[1] != 'x' && text[1] != 'X')) return false;
  const char* first = text.data() + 2;
  const char* last = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(first, last, value, 16);
  return ec == std::errc{} && ptr == last;
}

std::string hex(std::uint64_t value) {
  std::array<char, 24> text{};
  std::snprintf(text.data(), text.size(), "0x%llx", static_cast<unsigned long long>(value));
  return text.data();
}

std::optional<std::string> read_text(const fs::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() &&
         (s.back() == '\n' || s.back() == ' ' || s.back() == '\t' || s.back() == '\r'))
    s.remove_suffix(1);
  return s;
}

// The `vendor` or `device` file: "0x13fe\n".
std::optional<std::uint16_t> read_id(const fs::path& file) {
  const auto text = read_text(file);
  std::uint64_t value = 0;
  if (!text || !parse_hex(trim(*text), value) || value > 0xFFFF) return std::nullopt;
  return static_cast<std::uint16_t>(value);
}

std::string join(const std::vector<std::string>& items, std::string_view separator) {
  std::string out;
  for (const auto& item : items) {
    if (!out.empty()) out += separator;
    out += item;
  }
  return out;
}

// Why a PCI-1716's function cannot be used, or nothing when its I/O BAR is fine.
std::optional<std::string> check_card(const fs::path& dir, CardLocation& card) {
  const auto resource = read_text(dir / "resource");
  if (!resource) return "cannot read " + (dir / "resource").string();
  std::vector<ResourceLine> lines;
  if (auto parsed = parse_resource(*resource, lines); !parsed)
    return (dir / "resource").string() + ": " + parsed.reason;
  if (auto bar = io_bar(lines, kIoBar, card.io_base, card.io_length); !bar) return bar.reason;
  if (card.io_length < kIoLength)
    return "BAR 2 is " + std::to_string(card.io_length) + " bytes, the register map needs " +
           std::to_string(kIoLength);
  // A kernel driver owning the card would race rigd for the same registers.
  std::error_code ec;
  if (fs::exists(fs::symlink_status(dir / "driver", ec))) {
    const auto target = fs::read_symlink(dir / "driver", ec);
    return "bound to the kernel driver '" + (ec ? std::string("?") : target.filename().string()) +
           "'; unbind it first (echo " + card.slot + " > " + (dir / "driver" / "unbind").string() +
           ")";
  }
  // With no driver bound nothing may have enabled I/O decoding (PCI command register bit 0,
  // config space offset 4; the first 64 bytes of `config` are world-readable). Checked only
  // when the file is there: a fake tree need not have it.
  if (const auto config = read_text(dir / "config"); config && config->size() >= 6) {
    const auto command = static_cast<unsigned char>((*config)[4]);
    if ((command & 0x01u) == 0)
      return "I/O space decoding is off in its PCI command register (no driver enabled the "
             "card): echo 1 > " +
             (dir / "enable").string() + " as root";
  }
  return std::nullopt;
}

}  // namespace

SetupResult parse_resource(std::string_view text, std::vector<ResourceLine>& lines) {
  lines.clear();
  std::size_t number = 0;
  while (!text.empty()) {
    ++number;
    const auto end = text.find('\n');
    std::string_view line = trim(text.substr(0, end));
    text.remove_prefix(end == std::string_view::npos ? text.size() : end + 1);
    if (line.empty() && text.empty()) break;
    std::array<std::uint64_t, 3> fields{};
    std::size_t count = 0;
    while (!line.empty()) {
      const auto space = line.find(' ');
      const auto field = line.substr(0, space);
      line.remove_prefix(space == std::string_view::npos ? line.size() : space + 1);
      line = trim(line);
      if (count == fields.size() || !parse_hex(field, fields[count]))
        return SetupResult::failure("line " + std::to_string(number) +
                                    ": expected three 0x-hexadecimal fields (start end flags)");
      ++count;
    }
    if (count != fields.size())
      return SetupResult::failure("line " + std::to_string(number) +
                                  ": expected three 0x-hexadecimal fields (start end flags)");
    lines.push_back({fields[0], fields[1], fields[2]});
  }
  return SetupResult::success();
}

SetupResult io_bar(const std::vector<ResourceLine>& lines, unsigned bar, std::uint64_t& start,
                   std::uint64_t& length) {
  const std::string name = "BAR " + std::to_string(bar);
  if (bar >= lines.size())
    return SetupResult::failure(name + " is missing from the resource file (" +
                                std::to_string(lines.size()) + " lines)");
  const ResourceLine& line = lines[bar];
  if (line.start == 0 && line.end == 0)
    return SetupResult::failure(name + " is not assigned (resource line all zero)");
  if ((line.flags & kIoResourceIo) == 0)
    return SetupResult::failure(name + " is not an I/O BAR (flags " + hex(line.flags) +
                                ", IORESOURCE_IO 0x100 clear); this is not the register window "
                                "of a PCI-1710-series card");
  if (line.end < line.start)
    return SetupResult::failure(name + " ends (" + hex(line.end) + ") before it starts (" +
                                hex(line.start) + ")");
  start = line.start;
  length = line.end - line.start + 1;
  return SetupResult::success();
}

SetupResult scan(const fs::path& sysfs_root, ScanResult& result) {
  result = {};
  const fs::path devices = sysfs_root / "bus" / "pci" / "devices";
  std::error_code ec;
  fs::directory_iterator it(devices, ec);
  if (ec) return SetupResult::failure("cannot list " + devices.string() + ": " + ec.message());
  std::vector<fs::path> dirs;
  for (; it != fs::directory_iterator(); it.increment(ec)) {
    if (ec) return SetupResult::failure("cannot list " + devices.string() + ": " + ec.message());
    dirs.push_back(it->path());
  }
  std::sort(dirs.begin(), dirs.end());  // stable, slot-ordered messages
  for (const auto& dir : dirs) {
    const auto vendor = read_id(dir / "vendor");
    if (!vendor || *vendor != kVendorId) continue;
    const auto device = read_id(dir / "device");
    const std::string slot = dir.filename().string();
    std::array<char, 16> id{};
    std::snprintf(id.data(), id.size(), "%04x:%04x", *vendor, device ? *device : 0u);
    result.advantech.push_back(slot + " (" + (device ? std::string(id.data()) : "13fe:?") + ")");
    if (!device || *device != kDeviceId) continue;
    CardLocation card{slot, dir, 0, 0};
    if (auto problem = check_card(dir, card))
      result.unusable.push_back(slot + ": " + *problem);
    else
      result.cards.push_back(std::move(card));
  }
  return SetupResult::success();
}

std::string normalise_slot(std::string_view slot) {
  if (std::count(slot.begin(), slot.end(), ':') == 1) return "0000:" + std::string(slot);
  return std::string(slot);
}

bool read_board_id(PortIo& port, unsigned& id) noexcept {
  std::uint16_t word = 0;
  if (!port.read16(reg::kBoardId, word)) return false;
  id = word & 0x0Fu;  // bits 3..0; the rest are not specified (Appendix C, BASE+20)
  return true;
}

SetupResult open_card(const fs::path& sysfs_root, const Selector& selector,
                      const PortOpener& opener, OpenedCard& opened) {
  ScanResult found;
  if (auto listed = scan(sysfs_root, found); !listed) return listed;
  const fs::path devices = sysfs_root / "bus" / "pci" / "devices";
  const std::string seen = found.advantech.empty()
                               ? "no Advantech (13fe) PCI function at all"
                               : "Advantech functions seen: " + join(found.advantech, ", ");
  const std::string unusable =
      found.unusable.empty() ? "" : "; unusable PCI-1716: " + join(found.unusable, "; ");

  std::vector<CardLocation> candidates;
  if (!selector.slot.empty()) {
    const std::string slot = normalise_slot(selector.slot);
    for (const auto& card : found.cards)
      if (card.slot == slot) candidates.push_back(card);
    if (candidates.empty()) {
      for (const auto& problem : found.unusable)
        if (problem.rfind(slot + ":", 0) == 0)
          return SetupResult::failure("PCI-1716 at slot " + problem);
      return SetupResult::failure("no PCI-1716 (13fe:1716) at slot " + slot + " under " +
                                  devices.string() + " (" + seen + unusable + ")");
    }
  } else {
    candidates = found.cards;
  }
  if (candidates.empty())
    return SetupResult::failure("no PCI-1716 (13fe:1716) under " + devices.string() + " (" + seen +
                                unusable + ")");
  if (candidates.size() > 1 && !selector.board_id) {
    std::vector<std::string> slots;
    for (const auto& card : candidates) slots.push_back(card.slot);
    return SetupResult::failure(std::to_string(candidates.size()) + " PCI-1716 cards found (" +
                                join(slots, ", ") + "): set slot or board_id to choose one");
  }

  std::vector<std::string> ids;  // "slot: ID n" of every card read
  for (const auto& card : candidates) {
    std::string error;
    auto port = opener(card, error);
    if (!port) return SetupResult::failure("PCI-1716 at " + card.slot + ": " + error);
    unsigned id = 0;
    if (!read_board_id(*port, id))
      return SetupResult::failure("PCI-1716 at " + card.slot +
                                  ": reading the board ID (BASE+20) failed");
    ids.push_back(card.slot + ": ID " + std::to_string(id));
    if (selector.board_id && id != *selector.board_id) continue;
    if (opened.port) {
      return SetupResult::failure("board ID " + std::to_string(id) +
                                  " is set on more than one "
                                  "PCI-1716 (" +
                                  opened.location.slot + " and " + card.slot +
                                  "): set slot to choose one");
    }
    opened = OpenedCard{card, std::move(port), id};
  }
  if (!opened.port)
    return SetupResult::failure("no PCI-1716 with board ID " +
                                std::to_string(selector.board_id.value_or(0)) + " (read " +
                                join(ids, ", ") + ")");
  return SetupResult::success();
}

}  // namespace rig::pci1716

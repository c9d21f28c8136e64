#pragma once
// Finding PCI-1716 cards without a kernel driver: the PCI functions under
// <sysfs_root>/bus/pci/devices whose vendor/device files read 0x13fe/0x1716, their I/O BAR from
// the `resource` file, and the choice of one card by slot or by the board-ID DIP switch. The
// root is a parameter so the tests run on a fake tree in a temporary directory.
//
// Non-RT only (allocates, reads files).

#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "pci1716/port_io.hpp"
#include "rig/status.hpp"

namespace rig::pci1716 {

// One BAR line of a sysfs `resource` file: "0x%016llx 0x%016llx 0x%016llx" = start end flags.
struct ResourceLine {
  std::uint64_t start = 0;
  std::uint64_t end = 0;
  std::uint64_t flags = 0;
};
inline constexpr std::uint64_t kIoResourceIo = 0x100;  // IORESOURCE_IO (linux/ioport.h)

// Parses a whole `resource` file. A failure names the line (1-based) and what is wrong.
[[nodiscard]] SetupResult parse_resource(std::string_view text, std::vector<ResourceLine>& lines);
// The start and length of BAR `bar` if it is an I/O BAR; otherwise a failure saying what it is
// (absent, unassigned, a memory BAR).
[[nodiscard]] SetupResult io_bar(const std::vector<ResourceLine>& lines, unsigned bar,
                                 std::uint64_t& start, std::uint64_t& length);

// A PCI-1716 whose I/O BAR is usable.
struct CardLocation {
  std::string slot;                  // "0000:03:00.0"
  std::filesystem::path device_dir;  // <root>/bus/pci/devices/<slot>
  std::uint64_t io_base = 0;
  std::uint64_t io_length = 0;
};

struct ScanResult {
  std::vector<CardLocation> cards;
  // PCI-1716s that cannot be used, one sentence each ("0000:04:00.0: BAR 2 is ...").
  std::vector<std::string> unusable;
  // Every Advantech (13fe) function seen, "0000:05:00.0 (13fe:1723)", for "none found".
  std::vector<std::string> advantech;
};

// Lists the cards under `sysfs_root`. Fails only when the devices directory cannot be read.
[[nodiscard]] SetupResult scan(const std::filesystem::path& sysfs_root, ScanResult& result);

// "03:00.0" -> "0000:03:00.0" (lspci prints slots without the domain); other text unchanged.
[[nodiscard]] std::string normalise_slot(std::string_view slot);

struct Selector {
  std::string slot;                  // empty = any
  std::optional<unsigned> board_id;  // the DIP switch, read at BASE+20 bits 3..0
};

// Opens a card's register window; on failure returns null and says why in `error`.
using PortOpener =
    std::function<std::unique_ptr<PortIo>(const CardLocation& card, std::string& error)>;

struct OpenedCard {
  CardLocation location;
  std::unique_ptr<PortIo> port;
  unsigned board_id = 0;
};

// Reads the board-ID DIP switch through an opened port.
[[nodiscard]] bool read_board_id(PortIo& port, unsigned& id) noexcept;

// Scans, selects and opens one card. Errors: none found (listing the 13fe functions seen and
// the unusable cards), several found without a selector, no card at the slot, no card with the
// board ID (listing the IDs read), the same board ID on several cards, the opener's error.
[[nodiscard]] SetupResult open_card(const std::filesystem::path& sysfs_root,
                                    const Selector& selector, const PortOpener& opener,
                                    OpenedCard& opened);

}  // namespace rig::pci1716

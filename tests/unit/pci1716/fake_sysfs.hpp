#pragma once
// A fake /sys in a temporary directory: PCI functions with the vendor, device and resource
// files the discovery reads, and optionally a 32-byte regular file as resource2 (pread/pwrite
// on it behave like the kernel's resource file for whole-register accesses).

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <string>

namespace rig::pci1716::test {

class FakeSysfs {
 public:
  FakeSysfs() {
    std::string templ = (std::filesystem::temp_directory_path() / "rig_sysfs_XXXXXX").string();
    if (::mkdtemp(templ.data()) == nullptr) throw std::runtime_error("mkdtemp failed");
    root_ = templ;
    std::filesystem::create_directories(devices());
  }
  ~FakeSysfs() {
    std::error_code ec;
    std::filesystem::remove_all(root_, ec);
  }
  FakeSysfs(const FakeSysfs&) = delete;
  FakeSysfs& operator=(const FakeSysfs&) = delete;

  [[nodiscard]] const std::filesystem::path& root() const { return root_; }
  [[nodiscard]] std::filesystem::path devices() const { return root_ / "bus" / "pci" / "devices"; }
  [[nodiscard]] std::filesystem::path dir(const std::string& slot) const {
    return devices() / slot;
  }

  // A function with `vendor`/`device`; `resource` is the resource file's text as given.
  void add(const std::string& slot, std::uint16_t vendor, std::uint16_t device,
           const std::string& resource) {
    std::filesystem::create_directories(dir(slot));
    write(dir(slot) / "vendor", hex4(vendor) + "\n");
    write(dir(slot) / "device", hex4(device) + "\n");
    write(dir(slot) / "resource", resource);
  }
  // A PCI-1716 whose BAR 2 is an I/O BAR at `io_base` of 32 bytes (the other BARs memory or
  // unused, as lspci shows them on the PCI-1710 series).
  void add_card(const std::string& slot, std::uint64_t io_base = 0xe000) {
    add(slot, 0x13fe, 0x1716, resource_text(io_base, io_base + 31, 0x40101));
  }
  // Six BAR lines and the ROM line; BAR 2 as given, BAR 0 a memory BAR, the others unused.
  static std::string resource_text(std::uint64_t start2, std::uint64_t end2, std::uint64_t flags2) {
    std::string text =
        line(0xf7c00000, 0xf7c0007f, 0x40200) + line(0, 0, 0) + line(start2, end2, flags2);
    for (int i = 3; i < 7; ++i) text += line(0, 0, 0);
    return text;
  }
  static std::string line(std::uint64_t start, std::uint64_t end, std::uint64_t flags) {
    char text[80];
    std::snprintf(text, sizeof text, "0x%016llx 0x%016llx 0x%016llx\n",
                  static_cast<unsigned long long>(start), static_cast<unsigned long long>(end),
                  static_cast<unsigned long long>(flags));
    return text;
  }

  // The register window as a 32-byte regular file, board ID in bytes 20..21.
  void add_register_file(const std::string& slot, std::uint16_t board_id) {
    std::string bytes(32, '\0');
    bytes[20] = static_cast<char>(board_id & 0xFF);
    write(dir(slot) / "resource2", bytes);
  }
  [[nodiscard]] std::uint16_t register_word(const std::string& slot, std::size_t offset) const {
    std::ifstream in(dir(slot) / "resource2", std::ios::binary);
    std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    return static_cast<std::uint16_t>(static_cast<unsigned char>(bytes.at(offset)) |
                                      (static_cast<unsigned char>(bytes.at(offset + 1)) << 8));
  }

  static void write(const std::filesystem::path& file, const std::string& text) {
    std::ofstream out(file, std::ios::binary | std::ios::trunc);
    out << text;
  }

 private:
  static std::string hex4(std::uint16_t v) {
    char text[8];
    std::snprintf(text, sizeof text, "0x%04x", v);
    return text;
  }
  std::filesystem::path root_;
};

}  // namespace rig::pci1716::test

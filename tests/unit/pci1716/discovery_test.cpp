// Finding PCI-1716 cards in a fake sysfs tree, and the sysfs PortIo on a regular file.
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <map>

#include "card_model.hpp"
#include "fake_sysfs.hpp"
#include "pci1716/sysfs_discovery.hpp"
#include "pci1716/sysfs_port.hpp"
#include "support/as_unprivileged.hpp"

namespace rig::pci1716 {
namespace {

using test::CardModel;
using test::FakeSysfs;
using ::testing::HasSubstr;
using ::testing::Not;

// Opens a CardModel with the board ID given per slot, and records what it was asked to open.
struct ModelOpener {
  std::map<std::string, int> ids;
  std::vector<CardLocation> opened;
  std::string refuse;  // slot whose opening fails
  PortOpener fn() {
    return [this](const CardLocation& card, std::string& error) -> std::unique_ptr<PortIo> {
      opened.push_back(card);
      if (card.slot == refuse) {
        error = "permission denied (test)";
        return nullptr;
      }
      auto model = std::make_unique<CardModel>();
      model->set_board_id(ids.count(card.slot) ? ids.at(card.slot) : 0);
      return model;
    };
  }
};

TEST(ParseResource, ReadsStartEndAndFlagsOfEveryLine) {
  std::vector<ResourceLine> lines;
  ASSERT_TRUE(parse_resource(FakeSysfs::resource_text(0xe000, 0xe01f, 0x40101), lines));
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[0].start, 0xf7c00000u);
  EXPECT_EQ(lines[0].flags, 0x40200u);
  EXPECT_EQ(lines[2].start, 0xe000u);
  EXPECT_EQ(lines[2].end, 0xe01fu);
  EXPECT_EQ(lines[2].flags, 0x40101u);
}

TEST(ParseResource, NamesTheLineOfAMalformedField) {
  std::vector<ResourceLine> lines;
  const std::string text = FakeSysfs::line(0, 0, 0) + FakeSysfs::line(0, 0, 0) +
                           "0x000000000000e000 0xZZ 0x0000000000040101\n";
  const auto result = parse_resource(text, lines);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.reason, HasSubstr("line 3"));
}

TEST(ParseResource, RefusesALineWithTwoFieldsOrFour) {
  std::vector<ResourceLine> lines;
  EXPECT_FALSE(parse_resource("0x0 0x1\n", lines));
  EXPECT_FALSE(parse_resource("0x0 0x1 0x100 0x5\n", lines));
  EXPECT_FALSE(parse_resource("e000 e01f 101\n", lines));  // no 0x: not the kernel's format
}

TEST(IoBar, LengthIsEndMinusStartPlusOne) {
  std::vector<ResourceLine> lines;
  ASSERT_TRUE(parse_resource(FakeSysfs::resource_text(0xd000, 0xd01f, 0x40101), lines));
  std::uint64_t start = 0, length = 0;
  ASSERT_TRUE(io_bar(lines, 2, start, length));
  EXPECT_EQ(start, 0xd000u);
  EXPECT_EQ(length, 32u);
}

TEST(IoBar, SaysWhenTheBarIsAMemoryBarUnassignedOrMissing) {
  std::vector<ResourceLine> lines;
  ASSERT_TRUE(parse_resource(FakeSysfs::resource_text(0xfe000000, 0xfe00001f, 0x40200), lines));
  std::uint64_t start = 0, length = 0;
  const auto memory = io_bar(lines, 2, start, length);
  EXPECT_FALSE(memory);
  EXPECT_THAT(memory.reason, HasSubstr("not an I/O BAR"));
  EXPECT_THAT(io_bar(lines, 1, start, length).reason, HasSubstr("not assigned"));
  EXPECT_THAT(io_bar(lines, 9, start, length).reason, HasSubstr("missing"));
}

TEST(Scan, FindsOnlyAdvantechDevice1716AndListsOtherAdvantechFunctions) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0");
  sys.add("0000:04:00.0", 0x13fe, 0x1723, FakeSysfs::resource_text(0xd000, 0xd01f, 0x40101));
  sys.add("0000:00:1f.0", 0x8086, 0x1716, FakeSysfs::resource_text(0xc000, 0xc01f, 0x40101));
  ScanResult found;
  ASSERT_TRUE(scan(sys.root(), found));
  ASSERT_EQ(found.cards.size(), 1u);
  EXPECT_EQ(found.cards[0].slot, "0000:03:00.0");
  EXPECT_EQ(found.cards[0].io_base, 0xe000u);
  EXPECT_EQ(found.cards[0].io_length, 32u);
  EXPECT_EQ(found.advantech.size(), 2u);  // the Intel function with device 1716 is not one
}

TEST(OpenCard, NoCardListsTheAdvantechFunctionsSeen) {
  FakeSysfs sys;
  sys.add("0000:04:00.0", 0x13fe, 0x1723, FakeSysfs::resource_text(0xd000, 0xd01f, 0x40101));
  ModelOpener opener;
  OpenedCard card;
  const auto result = open_card(sys.root(), {}, opener.fn(), card);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.reason, HasSubstr("no PCI-1716"));
  EXPECT_THAT(result.reason, HasSubstr("0000:04:00.0 (13fe:1723)"));
  EXPECT_TRUE(opener.opened.empty());
}

TEST(OpenCard, AnEmptyTreeSaysNoAdvantechFunctionAtAll) {
  FakeSysfs sys;
  ModelOpener opener;
  OpenedCard card;
  EXPECT_THAT(open_card(sys.root(), {}, opener.fn(), card).reason,
              HasSubstr("no Advantech (13fe) PCI function"));
}

TEST(OpenCard, AMissingDevicesDirectoryIsAnError) {
  ModelOpener opener;
  OpenedCard card;
  const auto result = open_card("/nonexistent/rig_sysfs", {}, opener.fn(), card);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.reason, HasSubstr("cannot list"));
}

TEST(OpenCard, TheOnlyCardIsOpenedAtItsIoBarAndItsBoardIdRead) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0", 0xe800);
  ModelOpener opener;
  opener.ids["0000:03:00.0"] = 9;
  OpenedCard card;
  ASSERT_TRUE(open_card(sys.root(), {}, opener.fn(), card));
  EXPECT_EQ(card.location.slot, "0000:03:00.0");
  EXPECT_EQ(card.location.io_base, 0xe800u);
  EXPECT_EQ(card.location.device_dir, sys.dir("0000:03:00.0"));
  EXPECT_EQ(card.board_id, 9u);
  ASSERT_NE(card.port, nullptr);
}

TEST(OpenCard, SeveralCardsWithoutASelectorIsAnErrorNamingThem) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0");
  sys.add_card("0000:05:00.0", 0xd000);
  ModelOpener opener;
  OpenedCard card;
  const auto result = open_card(sys.root(), {}, opener.fn(), card);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.reason, HasSubstr("2 PCI-1716 cards found"));
  EXPECT_THAT(result.reason, HasSubstr("0000:03:00.0"));
  EXPECT_THAT(result.reason, HasSubstr("0000:05:00.0"));
  EXPECT_TRUE(opener.opened.empty());
}

TEST(OpenCard, SlotSelectsOneOfSeveralWithOrWithoutTheDomain) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0", 0xe000);
  sys.add_card("0000:05:00.0", 0xd000);
  for (const std::string slot : {"0000:05:00.0", "05:00.0"}) {
    ModelOpener opener;
    OpenedCard card;
    ASSERT_TRUE(open_card(sys.root(), {slot, std::nullopt}, opener.fn(), card)) << slot;
    EXPECT_EQ(card.location.slot, "0000:05:00.0");
    EXPECT_EQ(card.location.io_base, 0xd000u);
    ASSERT_EQ(opener.opened.size(), 1u);  // the other card is never touched
  }
}

TEST(OpenCard, ASlotWithNoCardIsAnError) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0");
  ModelOpener opener;
  OpenedCard card;
  const auto result = open_card(sys.root(), {"0000:07:00.0", std::nullopt}, opener.fn(), card);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.reason, HasSubstr("no PCI-1716 (13fe:1716) at slot 0000:07:00.0"));
}

TEST(OpenCard, BoardIdSelectsTheCardWhoseDipSwitchMatches) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0", 0xe000);
  sys.add_card("0000:05:00.0", 0xd000);
  ModelOpener opener;
  opener.ids = {{"0000:03:00.0", 3}, {"0000:05:00.0", 5}};
  OpenedCard card;
  ASSERT_TRUE(open_card(sys.root(), {"", 5u}, opener.fn(), card));
  EXPECT_EQ(card.location.slot, "0000:05:00.0");
  EXPECT_EQ(card.board_id, 5u);
}

TEST(OpenCard, ABoardIdNoCardHasListsTheIdsRead) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0", 0xe000);
  sys.add_card("0000:05:00.0", 0xd000);
  ModelOpener opener;
  opener.ids = {{"0000:03:00.0", 3}, {"0000:05:00.0", 5}};
  OpenedCard card;
  const auto result = open_card(sys.root(), {"", 7u}, opener.fn(), card);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.reason, HasSubstr("no PCI-1716 with board ID 7"));
  EXPECT_THAT(result.reason, HasSubstr("0000:03:00.0: ID 3"));
  EXPECT_THAT(result.reason, HasSubstr("0000:05:00.0: ID 5"));
}

TEST(OpenCard, TheSameBoardIdOnTwoCardsIsAnError) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0", 0xe000);
  sys.add_card("0000:05:00.0", 0xd000);
  ModelOpener opener;
  opener.ids = {{"0000:03:00.0", 2}, {"0000:05:00.0", 2}};
  OpenedCard card;
  const auto result = open_card(sys.root(), {"", 2u}, opener.fn(), card);
  EXPECT_FALSE(result);
  EXPECT_THAT(result.reason, HasSubstr("more than one"));
}

TEST(OpenCard, ACardWhoseBar2IsNotIoIsReportedNotOpened) {
  FakeSysfs sys;
  sys.add("0000:03:00.0", 0x13fe, 0x1716,
          FakeSysfs::resource_text(0xfe000000, 0xfe00001f, 0x40200));
  ModelOpener opener;
  OpenedCard card;
  const auto any = open_card(sys.root(), {}, opener.fn(), card);
  EXPECT_FALSE(any);
  EXPECT_THAT(any.reason, HasSubstr("0000:03:00.0: BAR 2 is not an I/O BAR"));
  const auto by_slot = open_card(sys.root(), {"0000:03:00.0", std::nullopt}, opener.fn(), card);
  EXPECT_THAT(by_slot.reason, HasSubstr("BAR 2 is not an I/O BAR"));
  EXPECT_TRUE(opener.opened.empty());
}

TEST(OpenCard, AMalformedResourceFileIsReportedWithItsPath) {
  FakeSysfs sys;
  sys.add("0000:03:00.0", 0x13fe, 0x1716, "garbage\n");
  ModelOpener opener;
  OpenedCard card;
  const auto result = open_card(sys.root(), {}, opener.fn(), card);
  EXPECT_THAT(result.reason, HasSubstr("resource: line 1"));
}

TEST(OpenCard, AnIoBarShorterThanTheRegisterMapIsRefused) {
  FakeSysfs sys;
  sys.add("0000:03:00.0", 0x13fe, 0x1716, FakeSysfs::resource_text(0xe000, 0xe00f, 0x40101));
  ModelOpener opener;
  OpenedCard card;
  EXPECT_THAT(open_card(sys.root(), {}, opener.fn(), card).reason, HasSubstr("16 bytes"));
}

TEST(OpenCard, ACardBoundToAKernelDriverIsRefused) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0");
  std::filesystem::create_directories(sys.root() / "bus" / "pci" / "drivers" / "adv_pci1710");
  std::filesystem::create_directory_symlink(sys.root() / "bus" / "pci" / "drivers" / "adv_pci1710",
                                            sys.dir("0000:03:00.0") / "driver");
  ModelOpener opener;
  OpenedCard card;
  const auto result = open_card(sys.root(), {}, opener.fn(), card);
  EXPECT_THAT(result.reason, HasSubstr("bound to the kernel driver 'adv_pci1710'"));
}

TEST(OpenCard, ACardWithIoDecodingOffSaysHowToEnableIt) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0");
  std::string config(64, '\0');
  FakeSysfs::write(sys.dir("0000:03:00.0") / "config", config);  // command register 0
  ModelOpener opener;
  OpenedCard card;
  const auto off = open_card(sys.root(), {}, opener.fn(), card);
  EXPECT_THAT(off.reason, HasSubstr("I/O space decoding is off"));
  config[4] = 0x01;  // I/O space enable
  FakeSysfs::write(sys.dir("0000:03:00.0") / "config", config);
  EXPECT_TRUE(open_card(sys.root(), {}, opener.fn(), card));
}

TEST(OpenCard, TheOpenersErrorIsPassedOnWithTheSlot) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0");
  ModelOpener opener;
  opener.refuse = "0000:03:00.0";
  OpenedCard card;
  const auto result = open_card(sys.root(), {}, opener.fn(), card);
  EXPECT_THAT(result.reason, HasSubstr("PCI-1716 at 0000:03:00.0: permission denied (test)"));
}

TEST(SysfsPort, WordsAndBytesLandAtTheirOffsetsInHostOrder) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0");
  sys.add_register_file("0000:03:00.0", 6);
  std::string error;
  auto port = SysfsPort::open(sys.dir("0000:03:00.0") / "resource2", 32, error);
  ASSERT_NE(port, nullptr) << error;
  std::uint16_t id = 0;
  ASSERT_TRUE(port->read16(20, id));
  EXPECT_EQ(id, 6u);
  ASSERT_TRUE(port->write16(10, 0xBEEF));
  ASSERT_TRUE(port->write8(9, 0x5A));
  EXPECT_EQ(sys.register_word("0000:03:00.0", 10), 0xBEEF);  // x86: little-endian
  EXPECT_EQ(sys.register_word("0000:03:00.0", 8) >> 8, 0x5A);
}

TEST(SysfsPort, AnAccessPastTheWindowFailsWithoutTouchingTheFile) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0");
  sys.add_register_file("0000:03:00.0", 0);
  std::string error;
  auto port = SysfsPort::open(sys.dir("0000:03:00.0") / "resource2", 32, error);
  ASSERT_NE(port, nullptr);
  errno = 1234;
  EXPECT_FALSE(port->write16(31, 1));
  EXPECT_EQ(port->last_error(), EINVAL);
  EXPECT_EQ(std::filesystem::file_size(sys.dir("0000:03:00.0") / "resource2"), 32u);
  EXPECT_EQ(errno, 1234);  // a signal handler's safe() must not clobber errno
}

TEST(SysfsPort, AMissingFileSaysSo) {
  std::string error;
  EXPECT_EQ(SysfsPort::open("/nonexistent/resource2", 32, error), nullptr);
  EXPECT_THAT(error, HasSubstr("/nonexistent/resource2"));
  EXPECT_THAT(error, HasSubstr("no such BAR file"));
}

TEST(SysfsPort, AccessErrorsExplainPermissionAndLockdown) {
  EXPECT_THAT(describe_access_error(EACCES, "/sys/x/resource2"), HasSubstr("run rigd as root"));
  EXPECT_THAT(describe_access_error(EPERM, "/sys/x/resource2"), HasSubstr("lockdown"));
  EXPECT_THAT(describe_access_error(EIO, "/sys/x/resource2"), Not(HasSubstr("root")));
}

TEST(SysfsPort, PermissionDeniedGivesTheFix) {
  FakeSysfs sys;
  sys.add_card("0000:03:00.0");
  sys.add_register_file("0000:03:00.0", 0);
  const auto resource = sys.dir("0000:03:00.0") / "resource2";
  ::chmod(resource.c_str(), 0);
  // As root (CI) the open runs in a child that dropped to nobody: root opens any file.
  const auto error = rig::testing::as_unprivileged([&] {
    std::string e;
    return SysfsPort::open(resource, 32, e) ? std::string("opened") : e;
  });
  EXPECT_THAT(error, HasSubstr("run rigd as root"));
}

}  // namespace
}  // namespace rig::pci1716

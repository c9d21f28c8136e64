// comedi_probe DEVICE: checks, inside the VM, that the comedi_test board behaves the way the VM
// tests rely on (tests/vm/README.md), and prints what it saw so the console log documents it.
// Exit status 0 when every check holds, 1 with a "FAIL:" line for each that does not.
//
// Checks, on the board comedi_test configures itself as (/dev/comedi4 with 4 legacy minors):
//   - an analog-input and an analog-output subdevice with 8 channels of 16 bits;
//   - AO counts written with comedi_data_write read back exactly (insn_read on the AO subdevice);
//   - a synchronous AI read of channel n returns what AO channel n last received (comedi_test's
//     loopback) in both AI ranges, the counts being the same and only their volts differing;
//   - one comedi_do_insnlist carrying write, read and read-back instructions executes them all, in
//     order, and reports their number.

#include <comedilib.h>

#include <array>
#include <cstdio>
#include <cstdlib>
#include <string>

namespace {

int failures = 0;

void check(bool ok, const std::string& what) {
  std::printf("%s: %s\n", ok ? "ok" : "FAIL", what.c_str());
  if (!ok) {
    ++failures;
  }
}

// A count that differs per channel and from mid-scale, so a read of the wrong channel or of the
// power-on value cannot pass.
lsampl_t pattern(unsigned chan, lsampl_t maxdata) {
  return static_cast<lsampl_t>((maxdata / 10u) * (chan + 1u) + 7u * chan);
}

comedi_insn make_insn(unsigned op, unsigned subdev, unsigned chan, lsampl_t* data) {
  comedi_insn insn{};
  insn.insn = op;
  insn.n = 1;
  insn.data = data;
  insn.subdev = subdev;
  insn.chanspec = CR_PACK(chan, 0, AREF_GROUND);
  return insn;
}

}  // namespace

int main(int argc, char** argv) {
  const char* file = argc > 1 ? argv[1] : "/dev/comedi4";
  comedi_t* dev = comedi_open(file);
  if (dev == nullptr) {
    std::printf("FAIL: comedi_open %s: %s\n", file, comedi_strerror(comedi_errno()));
    return 1;
  }
  std::printf("driver %s, board %s\n", comedi_get_driver_name(dev), comedi_get_board_name(dev));

  const int ai_found = comedi_find_subdevice_by_type(dev, COMEDI_SUBD_AI, 0);
  const int ao_found = comedi_find_subdevice_by_type(dev, COMEDI_SUBD_AO, 0);
  check(ai_found >= 0 && ao_found >= 0, "an AI and an AO subdevice");
  if (ai_found < 0 || ao_found < 0) {
    return 1;
  }
  const auto ai = static_cast<unsigned>(ai_found);
  const auto ao = static_cast<unsigned>(ao_found);
  const lsampl_t ai_max = comedi_get_maxdata(dev, ai, 0);
  const lsampl_t ao_max = comedi_get_maxdata(dev, ao, 0);
  const int channels = comedi_get_n_channels(dev, ao);
  std::printf("AI subdevice %u: %d channels, maxdata %u, %d ranges\n", ai,
              comedi_get_n_channels(dev, ai), ai_max, comedi_get_n_ranges(dev, ai, 0));
  std::printf("AO subdevice %u: %d channels, maxdata %u, %d ranges\n", ao, channels, ao_max,
              comedi_get_n_ranges(dev, ao, 0));
  check(channels == 8 && comedi_get_n_channels(dev, ai) == 8, "8 AI and 8 AO channels");
  check(ai_max == 65535 && ao_max == 65535, "16-bit converters");

  // What the AI reads before anything was written (comedi_test's power-on loopback).
  lsampl_t initial = 0;
  comedi_data_read(dev, ai, 0, 0, AREF_GROUND, &initial);
  std::printf("AI ch0 before any AO write: %u counts\n", initial);

  // comedi_test offers no calibration; record which converters comedilib can give.
  comedi_polynomial_t poly{};
  if (comedi_get_hardcal_converter(dev, ai, 0, 0, COMEDI_TO_PHYSICAL, &poly) == 0) {
    std::printf("hardcal converter for AI ch0 range 0: order %u, origin %g, c0 %g, c1 %g\n",
                poly.order, poly.expansion_origin, poly.coefficients[0], poly.coefficients[1]);
  } else {
    std::printf("hardcal converter for AI ch0: none\n");
  }
  std::printf("AI subdevice flags 0x%x (SDF_SOFT_CALIBRATED %s)\n",
              comedi_get_subdevice_flags(dev, ai),
              (comedi_get_subdevice_flags(dev, ai) & SDF_SOFT_CALIBRATED) != 0 ? "set" : "clear");

  for (unsigned chan = 0; chan < static_cast<unsigned>(channels); ++chan) {
    const lsampl_t want = pattern(chan, ao_max);
    const bool wrote = comedi_data_write(dev, ao, chan, 0, AREF_GROUND, want) >= 0;
    lsampl_t back = 0;
    const bool read = comedi_data_read(dev, ao, chan, 0, AREF_GROUND, &back) >= 0;
    check(wrote && read && back == want, "AO ch" + std::to_string(chan) + " reads back " +
                                             std::to_string(back) + " (wrote " +
                                             std::to_string(want) + ")");
  }

  for (unsigned chan = 0; chan < static_cast<unsigned>(channels); ++chan) {
    const lsampl_t want = pattern(chan, ao_max);
    std::array<lsampl_t, 2> by_range{};
    bool read = true;
    for (unsigned range = 0; range < 2; ++range) {
      read = read && comedi_data_read(dev, ai, chan, range, AREF_GROUND, &by_range[range]) >= 0;
    }
    comedi_range* r0 = comedi_get_range(dev, ai, chan, 0);
    comedi_range* r1 = comedi_get_range(dev, ai, chan, 1);
    std::printf("AI ch%u: %u counts = %.4f V in [%g, %g] V, %u counts = %.4f V in [%g, %g] V\n",
                chan, by_range[0], comedi_to_phys(by_range[0], r0, ai_max), r0->min, r0->max,
                by_range[1], comedi_to_phys(by_range[1], r1, ai_max), r1->min, r1->max);
    check(read && by_range[0] == want && by_range[1] == want,
          "AI ch" + std::to_string(chan) + " returns AO ch" + std::to_string(chan) +
              "'s counts in both ranges");
  }

  // One batch: write AO ch2 and ch3, read AI ch2 and ch3, read AO ch3 back.
  std::array<lsampl_t, 5> data{1111, 54321, 0, 0, 0};
  std::array<comedi_insn, 5> insns{
      make_insn(INSN_WRITE, ao, 2, &data[0]), make_insn(INSN_WRITE, ao, 3, &data[1]),
      make_insn(INSN_READ, ai, 2, &data[2]),  make_insn(INSN_READ, ai, 3, &data[3]),
      make_insn(INSN_READ, ao, 3, &data[4]),
  };
  comedi_insnlist list{static_cast<unsigned>(insns.size()), insns.data()};
  const int done = comedi_do_insnlist(dev, &list);
  std::printf("insnlist: %d of %zu done; AI ch2 %u, AI ch3 %u, AO ch3 read back %u\n", done,
              insns.size(), data[2], data[3], data[4]);
  check(done == static_cast<int>(insns.size()), "comedi_do_insnlist runs every instruction");
  check(data[2] == 1111 && data[3] == 54321 && data[4] == 54321,
        "reads in a batch see the batch's earlier writes");

  // Volts -> counts through the nominal converter for a sanity check of the loopback in volts.
  comedi_range* ao_range = comedi_get_range(dev, ao, 0, 0);
  const lsampl_t mid = comedi_from_phys(2.5, ao_range, ao_max);
  comedi_data_write(dev, ao, 0, 0, AREF_GROUND, mid);
  lsampl_t seen = 0;
  comedi_data_read(dev, ai, 0, 0, AREF_GROUND, &seen);
  const double volts = comedi_to_phys(seen, comedi_get_range(dev, ai, 0, 0), ai_max);
  std::printf("AO ch0 2.5 V -> %u counts -> AI ch0 %.5f V\n", mid, volts);
  check(volts > 2.5 - 20.0 / 65535.0 && volts < 2.5 + 20.0 / 65535.0,
        "2.5 V on AO ch0 reads as 2.5 V within one count on AI ch0");

  comedi_close(dev);
  std::printf("%d failure(s)\n", failures);
  return failures == 0 ? EXIT_SUCCESS : EXIT_FAILURE;
}

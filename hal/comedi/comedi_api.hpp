#pragma once
// The seam between ComediDevice and libcomedi: one virtual per comedilib call the device makes,
// named and typed as comedilib names and types it (member `comedi_x` calls `::comedi_x`), so the
// production path is comedilib itself and tests substitute a board modelled in memory.
//
// Two deviations from a one-to-one mirror, both about ownership and signal safety:
// - comedi_get_default_calibration_path returns a malloc'd string; the seam returns it as a
//   std::string (empty when comedilib has none) and frees comedilib's copy.
// - raw_insnlist is not a comedilib call: it is the plain COMEDI_INSNLIST ioctl on the device's
//   file descriptor, which is what comedi_do_insnlist issues too, minus comedilib's error
//   bookkeeping (and printing at higher log levels), so that safe() stays async-signal-safe.

#include <comedilib.h>

#include <string>

namespace rig::comedi {

class ComediApi {
 public:
  virtual ~ComediApi() = default;

  virtual comedi_t* comedi_open(const char* file) = 0;
  virtual int comedi_close(comedi_t* dev) = 0;
  virtual int comedi_errno() = 0;
  virtual const char* comedi_strerror(int error) = 0;
  virtual int comedi_fileno(comedi_t* dev) = 0;

  virtual const char* comedi_get_driver_name(comedi_t* dev) = 0;
  virtual const char* comedi_get_board_name(comedi_t* dev) = 0;
  virtual int comedi_get_n_subdevices(comedi_t* dev) = 0;
  virtual int comedi_get_subdevice_type(comedi_t* dev, unsigned subdevice) = 0;
  virtual int comedi_find_subdevice_by_type(comedi_t* dev, int type, unsigned start) = 0;
  virtual int comedi_get_subdevice_flags(comedi_t* dev, unsigned subdevice) = 0;
  virtual int comedi_get_n_channels(comedi_t* dev, unsigned subdevice) = 0;
  virtual lsampl_t comedi_get_maxdata(comedi_t* dev, unsigned subdevice, unsigned channel) = 0;
  virtual int comedi_get_n_ranges(comedi_t* dev, unsigned subdevice, unsigned channel) = 0;
  virtual comedi_range* comedi_get_range(comedi_t* dev, unsigned subdevice, unsigned channel,
                                         unsigned range) = 0;
  virtual int comedi_dio_config(comedi_t* dev, unsigned subdevice, unsigned channel,
                                unsigned direction) = 0;

  virtual std::string comedi_get_default_calibration_path(comedi_t* dev) = 0;
  virtual comedi_calibration_t* comedi_parse_calibration_file(const char* path) = 0;
  virtual void comedi_cleanup_calibration(comedi_calibration_t* calibration) = 0;
  virtual int comedi_get_softcal_converter(unsigned subdevice, unsigned channel, unsigned range,
                                           comedi_conversion_direction direction,
                                           const comedi_calibration_t* calibration,
                                           comedi_polynomial_t* polynomial) = 0;
  virtual int comedi_get_hardcal_converter(comedi_t* dev, unsigned subdevice, unsigned channel,
                                           unsigned range, comedi_conversion_direction direction,
                                           comedi_polynomial_t* polynomial) = 0;

  // RT: the per-cycle batch. Returns the number of instructions done, or -1.
  virtual int comedi_do_insnlist(comedi_t* dev, comedi_insnlist* list) noexcept = 0;
  // Async-signal-safe: ioctl(fd, COMEDI_INSNLIST, list). Returns the ioctl's result; errno is
  // left as the ioctl set it.
  virtual int raw_insnlist(int fd, comedi_insnlist* list) noexcept = 0;
};

// The real thing: every call goes to libcomedi (raw_insnlist to ioctl(2)).
class LibComedi final : public ComediApi {
 public:
  comedi_t* comedi_open(const char* file) override;
  int comedi_close(comedi_t* dev) override;
  int comedi_errno() override;
  const char* comedi_strerror(int error) override;
  int comedi_fileno(comedi_t* dev) override;

  const char* comedi_get_driver_name(comedi_t* dev) override;
  const char* comedi_get_board_name(comedi_t* dev) override;
  int comedi_get_n_subdevices(comedi_t* dev) override;
  int comedi_get_subdevice_type(comedi_t* dev, unsigned subdevice) override;
  int comedi_find_subdevice_by_type(comedi_t* dev, int type, unsigned start) override;
  int comedi_get_subdevice_flags(comedi_t* dev, unsigned subdevice) override;
  int comedi_get_n_channels(comedi_t* dev, unsigned subdevice) override;
  lsampl_t comedi_get_maxdata(comedi_t* dev, unsigned subdevice, unsigned channel) override;
  int comedi_get_n_ranges(comedi_t* dev, unsigned subdevice, unsigned channel) override;
  comedi_range* comedi_get_range(comedi_t* dev, unsigned subdevice, unsigned channel,
                                 unsigned range) override;
  int comedi_dio_config(comedi_t* dev, unsigned subdevice, unsigned channel,
                        unsigned direction) override;

  std::string comedi_get_default_calibration_path(comedi_t* dev) override;
  comedi_calibration_t* comedi_parse_calibration_file(const char* path) override;
  void comedi_cleanup_calibration(comedi_calibration_t* calibration) override;
  int comedi_get_softcal_converter(unsigned subdevice, unsigned channel, unsigned range,
                                   comedi_conversion_direction direction,
                                   const comedi_calibration_t* calibration,
                                   comedi_polynomial_t* polynomial) override;
  int comedi_get_hardcal_converter(comedi_t* dev, unsigned subdevice, unsigned channel,
                                   unsigned range, comedi_conversion_direction direction,
                                   comedi_polynomial_t* polynomial) override;

  int comedi_do_insnlist(comedi_t* dev, comedi_insnlist* list) noexcept override;
  int raw_insnlist(int fd, comedi_insnlist* list) noexcept override;
};

}  // namespace rig::comedi

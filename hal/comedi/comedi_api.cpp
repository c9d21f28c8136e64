#include "comedi/comedi_api.hpp"

#include <sys/ioctl.h>

#include <cstdlib>

namespace rig::comedi {

comedi_t* LibComedi::comedi_open(const char* file) {
  return ::comedi_open(file);
}
int LibComedi::comedi_close(comedi_t* dev) {
  return ::comedi_close(dev);
}
int LibComedi::comedi_errno() {
  return ::comedi_errno();
}
const char* LibComedi::comedi_strerror(int error) {
  return ::comedi_strerror(error);
}
int LibComedi::comedi_fileno(comedi_t* dev) {
  return ::comedi_fileno(dev);
}

const char* LibComedi::comedi_get_driver_name(comedi_t* dev) {
  return ::comedi_get_driver_name(dev);
}
const char* LibComedi::comedi_get_board_name(comedi_t* dev) {
  return ::comedi_get_board_name(dev);
}
int LibComedi::comedi_get_n_subdevices(comedi_t* dev) {
  return ::comedi_get_n_subdevices(dev);
}
int LibComedi::comedi_get_subdevice_type(comedi_t* dev, unsigned subdevice) {
  return ::comedi_get_subdevice_type(dev, subdevice);
}
int LibComedi::comedi_find_subdevice_by_type(comedi_t* dev, int type, unsigned start) {
  return ::comedi_find_subdevice_by_type(dev, type, start);
}
int LibComedi::comedi_get_subdevice_flags(comedi_t* dev, unsigned subdevice) {
  return ::comedi_get_subdevice_flags(dev, subdevice);
}
int LibComedi::comedi_get_n_channels(comedi_t* dev, unsigned subdevice) {
  return ::comedi_get_n_channels(dev, subdevice);
}
lsampl_t LibComedi::comedi_get_maxdata(comedi_t* dev, unsigned subdevice, unsigned channel) {
  return ::comedi_get_maxdata(dev, subdevice, channel);
}
int LibComedi::comedi_get_n_ranges(comedi_t* dev, unsigned subdevice, unsigned channel) {
  return ::comedi_get_n_ranges(dev, subdevice, channel);
}
comedi_range* LibComedi::comedi_get_range(comedi_t* dev, unsigned subdevice, unsigned channel,
                                          unsigned range) {
  return ::comedi_get_range(dev, subdevice, channel, range);
}
int LibComedi::comedi_dio_config(comedi_t* dev, unsigned subdevice, unsigned channel,
                                 unsigned direction) {
  return ::comedi_dio_config(dev, subdevice, channel, direction);
}

std::string LibComedi::comedi_get_default_calibration_path(comedi_t* dev) {
  char* path = ::comedi_get_default_calibration_path(dev);
  if (path == nullptr) return {};
  std::string result(path);
  std::free(path);  // comedilib hands over a malloc'd copy
  return result;
}
comedi_calibration_t* LibComedi::comedi_parse_calibration_file(const char* path) {
  return ::comedi_parse_calibration_file(path);
}
void LibComedi::comedi_cleanup_calibration(comedi_calibration_t* calibration) {
  ::comedi_cleanup_calibration(calibration);
}
int LibComedi::comedi_get_softcal_converter(unsigned subdevice, unsigned channel, unsigned range,
                                            comedi_conversion_direction direction,
                                            const comedi_calibration_t* calibration,
                                            comedi_polynomial_t* polynomial) {
  return ::comedi_get_softcal_converter(subdevice, channel, range, direction, calibration,
                                        polynomial);
}
int LibComedi::comedi_get_hardcal_converter(comedi_t* dev, unsigned subdevice, unsigned channel,
                                            unsigned range, comedi_conversion_direction direction,
                                            comedi_polynomial_t* polynomial) {
  return ::comedi_get_hardcal_converter(dev, subdevice, channel, range, direction, polynomial);
}

int LibComedi::comedi_do_insnlist(comedi_t* dev, comedi_insnlist* list) noexcept {
  return ::comedi_do_insnlist(dev, list);
}
int LibComedi::raw_insnlist(int fd, comedi_insnlist* list) noexcept {
  return ::ioctl(fd, COMEDI_INSNLIST, list);
}

}  // namespace rig::comedi

#include "comedi/open_error.hpp"

#include <cerrno>

namespace rig::comedi {

std::string open_error(const std::string& file, int error, ComediApi& api) {
  switch (error) {
    case ENOENT:
      return file +
             ": no such device file: is the comedi module loaded / the board attached "
             "(comedi_config)?";
    case EACCES:
    case EPERM:
      return file + ": permission denied: add the rigd user to the device's group (ls -l " + file +
             "), see the systemd unit";
    case ENODEV:
      // The comedi core refuses to open a minor no driver is attached to (unless root).
      return file + ": no board attached to this device file (comedi_config " + file +
             " DRIVER, or the driver's auto-configuration did not find the board)";
    case ENOTTY:
    case EINVAL:
      // comedilib's COMEDI_DEVINFO ioctl on a file that is no comedi device.
      return file + ": not a comedi device file";
    default: {
      const char* text = api.comedi_strerror(error);
      return file + ": cannot open: " + (text != nullptr ? text : "unknown error") + " (errno " +
             std::to_string(error) + ")";
    }
  }
}

}  // namespace rig::comedi

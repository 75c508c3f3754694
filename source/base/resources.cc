// What the machine has (memory, disk), for refusing impossible runs up
// front; see resources.h.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/resources.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

namespace InvertibleElasticity
{
  namespace Resources
  {
    double
    available_memory()
    {
      std::ifstream meminfo("/proc/meminfo");
      std::string   key;
      double        kilobytes = 0;
      std::string   unit;
      while (meminfo >> key >> kilobytes >> unit)
        if (key == "MemAvailable:")
          return kilobytes * 1024.;
      return static_cast<double>(sysconf(_SC_AVPHYS_PAGES)) *
             static_cast<double>(sysconf(_SC_PAGESIZE));
    }



    double
    available_disk(const std::string &path)
    {
      namespace fs = std::filesystem;
      std::error_code error;
      fs::path        p = fs::absolute(path, error);
      while (!p.empty() && !fs::exists(p, error) && p != p.parent_path())
        p = p.parent_path();
      const fs::space_info space = fs::space(p, error);
      // A pseudo file system (/proc) has no capacity: creating the folder
      // there fails and is reported as such.
      if (error || space.capacity == 0)
        return INFINITY;
      return static_cast<double>(space.available);
    }



    std::string
    format_bytes(const double bytes)
    {
      const char *units[] = {"B", "kB", "MB", "GB", "TB", "PB", "EB"};
      double      x       = bytes;
      unsigned    u       = 0;
      while (x >= 1000. && u < 6)
        {
          x /= 1000.;
          ++u;
        }
      if (x >= 1000.)
        return format_count(bytes) + " B";
      char text[32];
      std::snprintf(text, sizeof(text), "%.3g %s", x, units[u]);
      return text;
    }



    std::string
    format_count(const double x)
    {
      char text[32];
      if (x < 1e7 && x == std::floor(x))
        std::snprintf(text, sizeof(text), "%.0f", x);
      else
        std::snprintf(text, sizeof(text), "%.3g", x);
      return text;
    }



    void
    check_memory(const double bytes, const std::string &what)
    {
      const double available = available_memory();
      if (!(bytes <= available))
        throw InputError(what + " would need about " + format_bytes(bytes) +
                         " of memory; this machine has " +
                         format_bytes(available) + " available.");
    }
  } // namespace Resources
} // namespace InvertibleElasticity

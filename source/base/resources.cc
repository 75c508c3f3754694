// What the machine has (memory, disk), for refusing impossible runs up
// front; see resources.h.
#include <invertible_elasticity/base/errors.h>
#include <invertible_elasticity/base/resources.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <sys/resource.h>
#include <unistd.h>

namespace InvertibleElasticity
{
  namespace Resources
  {
    namespace
    {
      double
      machine_memory()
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

      /// What RLIMIT_AS leaves above the process's mapped pages (infinite
      /// without a limit).
      double
      address_space_left()
      {
        rlimit limit{};
        if (getrlimit(RLIMIT_AS, &limit) != 0 ||
            limit.rlim_cur == RLIM_INFINITY)
          return std::numeric_limits<double>::infinity();
        std::ifstream statm("/proc/self/statm");
        double        pages = 0;
        statm >> pages;
        const double mapped =
          pages * static_cast<double>(sysconf(_SC_PAGESIZE));
        return std::max(0., static_cast<double>(limit.rlim_cur) - mapped);
      }
    } // namespace



    double
    available_memory()
    {
      return std::min(machine_memory(), address_space_left());
    }



    bool
    memory_limited_by_address_space()
    {
      return address_space_left() < machine_memory();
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
        throw InputError(
          what + " would need about " + format_bytes(bytes) + " of memory; " +
          (memory_limited_by_address_space() ?
             "the process's address-space limit (ulimit -v) leaves " +
               format_bytes(available) + "." :
             "this machine has " + format_bytes(available) + " available."));
    }
  } // namespace Resources
} // namespace InvertibleElasticity

#ifndef invertible_elasticity_base_resources_h
#define invertible_elasticity_base_resources_h

#include <string>

namespace InvertibleElasticity
{
  /**
   * What the machine has, for refusing a run up front that could not end
   * (a mesh that does not fit in memory, output that does not fit on the
   * disk) instead of failing after a long wait with std::bad_alloc or a
   * full disk.
   */
  namespace Resources
  {
    /// The memory available to a new allocation, in bytes: MemAvailable of
    /// /proc/meminfo (else the free physical pages), at most what the
    /// process's address-space limit (ulimit -v, RLIMIT_AS) leaves above
    /// what it maps already.
    double
    available_memory();

    /// Whether the address-space limit, not the machine's memory, sets
    /// available_memory().
    bool
    memory_limited_by_address_space();

    /// The bytes free for an unprivileged user on the file system that
    /// holds @p path (or its nearest existing ancestor folder).
    double
    available_disk(const std::string &path);

    /// @p bytes for a message: "3.2 GB", "512 MB", "12 kB".
    std::string
    format_bytes(const double bytes);

    /// @p x for a message with three significant digits ("1.25e+12").
    std::string
    format_count(const double x);

    /**
     * Throws InputError if @p bytes exceed the available memory: "@p what
     * would need about 3.2 TB of memory; this machine has 22 GB
     * available."
     */
    void
    check_memory(const double bytes, const std::string &what);
  } // namespace Resources
} // namespace InvertibleElasticity

#endif

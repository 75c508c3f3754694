#ifndef invertible_elasticity_base_registry_h
#define invertible_elasticity_base_registry_h

#include <invertible_elasticity/base/errors.h>

#include <algorithm>
#include <string>
#include <vector>

namespace InvertibleElasticity
{
  /**
   * A list of named entries filled at load time by the static registration
   * of plugins (the energies, the obstacle shapes: the pattern of ASPECT's
   * plugin registries), sorted by name. @p Entry has a std::string name.
   * One list per Entry type, a function-local static, so that registration
   * from other translation units' static initialisers finds it
   * constructed. Use it from the library's own source files (the
   * registries' functions there), not from headers other programs
   * include.
   */
  template <typename Entry>
  class NamedRegistry
  {
  public:
    /// Add @p entry; InternalError naming @p kind ("energy") if its name is
    /// taken. Returns true (for the registration's static initialiser).
    static bool
    add(const Entry &entry, const std::string &kind)
    {
      auto &list = entries_();
      for (const auto &existing : list)
        if (existing.name == entry.name)
          throw InternalError("The " + kind + " '" + entry.name +
                              "' is registered twice.");
      list.push_back(entry);
      std::sort(list.begin(), list.end(), [](const Entry &a, const Entry &b) {
        return a.name < b.name;
      });
      return true;
    }

    /// The entries, sorted by name.
    static const std::vector<Entry> &
    entries()
    {
      return entries_();
    }

    /// The entry called @p name, or null.
    static const Entry *
    find(const std::string &name)
    {
      for (const auto &entry : entries_())
        if (entry.name == name)
          return &entry;
      return nullptr;
    }

    /// "name1|name2|...", for Patterns::Selection.
    static std::string
    selection_pattern()
    {
      std::string pattern;
      for (const auto &entry : entries_())
        pattern += (pattern.empty() ? "" : "|") + entry.name;
      return pattern;
    }

    /// "name1, name2, ... or nameN", for messages.
    static std::string
    name_list()
    {
      const auto &list = entries_();
      std::string text;
      for (unsigned int k = 0; k < list.size(); ++k)
        text += (k == 0               ? "" :
                 k + 1 == list.size() ? " or " :
                                        ", ") +
                list[k].name;
      return text;
    }

  private:
    static std::vector<Entry> &
    entries_()
    {
      static std::vector<Entry> list;
      return list;
    }
  };
} // namespace InvertibleElasticity

#endif

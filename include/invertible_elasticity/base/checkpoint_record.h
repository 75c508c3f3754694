#ifndef invertible_elasticity_base_checkpoint_record_h
#define invertible_elasticity_base_checkpoint_record_h

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

namespace InvertibleElasticity
{
  /**
   * One part's named record in a checkpoint (Output::Checkpoint): the
   * entries a stateful part (the time control, the energy account, the
   * results writer, contact's adaptive barrier stiffness) needs to go on
   * from the checkpoint's step as if the run had not stopped. A part
   * writes its entries with set() and add() and reads them with the typed
   * getters; the checkpoint's header holds them as lines `NAME.KEY VALUE`
   * and the container (CRCs, identity, the vectors) does not know them,
   * so that a new stateful part touches its own files only.
   *
   * The getters refuse what the part cannot use (a missing entry, one
   * that is there twice, a number that is not finite) by throwing
   * InputError naming the entry as `NAME.KEY` and the header it came
   * from, in the words of a damaged checkpoint; a part refuses a value it
   * cannot go on from (out of its range) with fail().
   */
  class CheckpointRecord
  {
  public:
    explicit CheckpointRecord(const std::string &name = "");

    const std::string &
    name() const
    {
      return record_name;
    }

    /// The entry @p key with the text @p value (replacing an earlier one
    /// of the same key). Keys are lower case words with underscores; a
    /// value is one line.
    void
    set(const std::string &key, const std::string &value);

    /// The entry @p key with the numbers @p values, separated by spaces,
    /// each with 17 significant digits (read back bit for bit).
    void
    set_numbers(const std::string &key, const std::vector<double> &values);

    /// The entry @p key with one number.
    void
    set(const std::string &key, const double value);

    /// The entry @p key with a count.
    void
    set_count(const std::string &key, const std::uint64_t value);

    /// One more entry @p key (a list: all() reads them in order).
    void
    add(const std::string &key, const std::string &value);

    /// The text of the entry @p key, there exactly once.
    const std::string &
    text(const std::string &key) const;

    /// Every entry @p key in order (none is allowed).
    std::vector<std::string>
    all(const std::string &key) const;

    /// The entry @p key as one finite number.
    double
    number(const std::string &key) const;

    /// The entry @p key as exactly @p n finite numbers.
    std::vector<double>
    numbers(const std::string &key, const unsigned int n) const;

    /// The entry @p key as a non-negative decimal count.
    std::uint64_t
    count(const std::string &key) const;

    /// Refuse (as fail()) an entry whose key is not one of @p keys: a part
    /// reads its record whole.
    void
    expect_only(const std::vector<std::string> &keys) const;

    /// A number as the records write them: the whole text, decimal (no
    /// hexadecimal form), finite and in the range of a double.
    static bool
    parse_number(const std::string &text, double &value);

    /// Throw InputError: the entry @p key of this record is wrong,
    /// because @p what.
    [[noreturn]] void
    fail(const std::string &key, const std::string &what) const;

    /// The entries as they are written (key, value), in order.
    const std::vector<std::pair<std::string, std::string>> &
    entries() const
    {
      return lines;
    }

    /// Where the record was read from, for the messages of the getters:
    /// @p prefix opens them (e.g. "--restart F: damaged checkpoint:
    /// F/checkpoint/header.txt") and @p advice closes them.
    void
    set_source(const std::string &prefix, const std::string &advice);

    /// Whether a key or record name is lower case letters, digits and
    /// underscores, starting with a letter.
    static bool
    valid_name(const std::string &name);

    bool
    operator==(const CheckpointRecord &other) const
    {
      return record_name == other.record_name && lines == other.lines;
    }

  private:
    std::string                                      record_name;
    std::vector<std::pair<std::string, std::string>> lines;
    std::string                                      source_prefix;
    std::string                                      source_advice;
  };
} // namespace InvertibleElasticity

#endif

#include "granular/json_duplicates.hpp"

#include <nlohmann/json.hpp>
#include <set>
#include <vector>

#include "granular/error.hpp"

namespace granular {
namespace {

using nlohmann::json;

// Walks the text as SAX events, keeping the keys seen in each open object
// and where it is (a JSON pointer token per open container).
class DuplicateFinder : public nlohmann::json_sax<json> {
 public:
  std::string duplicate;  // its pointer, once found

  bool null() override { return element(); }
  bool boolean(bool) override { return element(); }
  bool number_integer(number_integer_t) override { return element(); }
  bool number_unsigned(number_unsigned_t) override { return element(); }
  bool number_float(number_float_t, const string_t&) override { return element(); }
  bool string(string_t&) override { return element(); }
  bool binary(binary_t&) override { return element(); }
  bool start_object(std::size_t) override {
    element();
    open_.push_back({true, {}, {}, 0});
    return true;
  }
  bool key(string_t& k) override {
    Frame& f = open_.back();
    f.token = token(k);
    if (f.keys.insert(k).second) return true;
    for (const Frame& g : open_) duplicate += "/" + g.token;
    return false;  // stop here
  }
  bool end_object() override {
    open_.pop_back();
    return true;
  }
  bool start_array(std::size_t) override {
    element();
    open_.push_back({false, {}, {}, 0});
    return true;
  }
  bool end_array() override {
    open_.pop_back();
    return true;
  }
  bool parse_error(std::size_t, const std::string&, const nlohmann::detail::exception&) override { return false; }

 private:
  struct Frame {
    bool object;
    std::set<std::string> keys;
    std::string token;  // where in this container the parser is
    long next;  // arrays: the index of the next element
  };
  bool element() {
    if (!open_.empty() && !open_.back().object) open_.back().token = std::to_string(open_.back().next++);
    return true;
  }
  static std::string token(const std::string& key) {
    std::string out;
    for (char c : key) out += c == '~' ? "~0" : c == '/' ? "~1" : std::string(1, c);
    return out;
  }
  std::vector<Frame> open_;
};

}  // namespace

void refuse_duplicate_keys(const std::string& text, const std::string& origin) {
  DuplicateFinder finder;
  json::sax_parse(text, &finder, json::input_format_t::json, false);
  if (!finder.duplicate.empty())
    throw InputError(one_line(origin + ": " + finder.duplicate +
                              ": given twice in one object; expected each key once (the parser would keep the last)"));
}

}  // namespace granular

#pragma once
// Fields that modules publish for output. A module publishes only what it
// computes; viz writes whatever is here, so it needs no physics header, and a
// field nobody publishes is never allocated or written.
#include <functional>
#include <span>
#include <string>
#include <vector>

namespace abrade::core {

enum class FieldLocation { Element, Beam };

struct Field {
    std::string name;
    std::string unit; ///< SI unit, "-" for none
    FieldLocation where = FieldLocation::Element;
    int components = 1;
    /// Exactly one of these is set; it is called at write time (storage may move).
    std::function<std::span<const double>()> real;
    std::function<std::span<const unsigned char>()> flag;
};

class FieldRegistry {
  public:
    void publish(Field field) { fields_.push_back(std::move(field)); }
    const std::vector<Field>& all() const { return fields_; }
    const Field* find(const std::string& name) const {
        for (const Field& f : fields_)
            if (f.name == name) return &f;
        return nullptr;
    }

  private:
    std::vector<Field> fields_;
};

} // namespace abrade::core

#include "core/named_sets.hpp"

#include <algorithm>
#include <stdexcept>

namespace abrade::core {

void NamedSets::set(const std::string& name, std::vector<Index> members) {
    std::sort(members.begin(), members.end());
    members.erase(std::unique(members.begin(), members.end()), members.end());
    sets_[name] = std::move(members);
}

const std::vector<Index>& NamedSets::get(const std::string& name) const {
    const auto it = sets_.find(name);
    if (it == sets_.end()) throw std::out_of_range("no element set named '" + name + "'");
    return it->second;
}

std::vector<std::string> NamedSets::names() const {
    std::vector<std::string> out;
    for (const auto& [name, members] : sets_)
        out.push_back(name);
    return out;
}

std::vector<unsigned char> NamedSets::flags(const std::string& name, Index n) const {
    std::vector<unsigned char> out(static_cast<size_t>(n), 0);
    for (const Index i : get(name))
        out[static_cast<size_t>(i)] = 1;
    return out;
}

} // namespace abrade::core

#include "core/case_sets.hpp"

#include "core/errors.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>

namespace abrade::core {

namespace {

const char* const kCombinations[] = {"union", "intersection", "difference"};

std::string key(const std::string& name, const std::string& k) {
    return "set." + name + "." + k;
}

// The combination a set uses, or "" for a region.
std::string combination_of(const CaseFile& c, const std::string& name) {
    std::string found;
    for (const char* op : kCombinations)
        if (c.has(key(name, op))) {
            if (!found.empty())
                c.fail(key(name, op), "a set takes one of union, intersection, difference");
            found = op;
        }
    return found;
}

Vec3 vec(const CaseFile& c, const std::string& k) {
    const std::vector<double> v = c.reals(k);
    if (v.size() != 3) c.fail(k, "expected three values [x, y, z]");
    return Vec3(v[0], v[1], v[2]);
}

void need(const CaseFile& c, const std::string& name, const std::string& region,
          std::initializer_list<const char*> keys) {
    for (const char* k : keys)
        if (!c.has(key(name, k)))
            c.fail(key(name, "region"), "region '" + region + "' needs set." + name + "." + k);
}

std::vector<Index> region_members(const CaseFile& c, const std::string& name, const Body& body) {
    const std::string region = c.string(key(name, "region"));
    const auto& x = body.elements.position;
    const Index n = body.elements.size();
    std::function<bool(Index)> in;
    if (region == "all") {
        in = [](Index) { return true; };
    } else if (region == "box") {
        need(c, name, region, {"min", "max"});
        const Vec3 lo = vec(c, key(name, "min")), hi = vec(c, key(name, "max"));
        in = [&, lo, hi](Index i) {
            return (x[i].array() >= lo.array()).all() && (x[i].array() <= hi.array()).all();
        };
    } else if (region == "sphere") {
        need(c, name, region, {"centre", "radius"});
        const Vec3 o = vec(c, key(name, "centre"));
        const double r = c.real(key(name, "radius"));
        in = [&, o, r](Index i) { return (x[i] - o).norm() <= r; };
    } else if (region == "cylinder") {
        need(c, name, region, {"centre", "radius"});
        const Vec3 o = vec(c, key(name, "centre"));
        const Vec3 axis = vec(c, key(name, "axis"));
        if (axis.norm() == 0) c.fail(key(name, "axis"), "the axis has no direction");
        const Vec3 a = axis.normalized();
        const double r = c.real(key(name, "radius"));
        in = [&, o, a, r](Index i) {
            const Vec3 d = x[i] - o;
            return (d - d.dot(a) * a).norm() <= r;
        };
    } else if (region == "half_space") {
        need(c, name, region, {"point", "normal"});
        const Vec3 p = vec(c, key(name, "point")), nrm = vec(c, key(name, "normal"));
        if (nrm.norm() == 0) c.fail(key(name, "normal"), "the normal has no direction");
        in = [&, p, nrm](Index i) { return (x[i] - p).dot(nrm) >= 0; };
    } else if (region == "boundary") {
        need(c, name, region, {"part"});
        const std::string part = c.string(key(name, "part"));
        const auto names = body.shape.part_names();
        const auto it = std::find(names.begin(), names.end(), part);
        if (it == names.end()) {
            std::string list;
            for (const auto& p : names)
                list += (list.empty() ? "" : ", ") + p;
            c.fail(key(name, "part"), "shape '" + to_string(body.shape.kind) +
                                          "' has no boundary part '" + part +
                                          "'; its parts: " + list);
        }
        const auto k = static_cast<size_t>(it - names.begin());
        const double d = c.real_if(key(name, "distance")).value_or(0.5 * body.report.mean_radius);
        in = [&, k, d](Index i) {
            return body.shape.part_distances(x[i])[k] + body.elements.radius[i] >= -d;
        };
    } else if (region == "ids") {
        need(c, name, region, {"file"});
        const auto file = c.dir() / c.string(key(name, "file"));
        std::ifstream is(file);
        if (!is) c.fail(key(name, "file"), "cannot open " + file.string());
        std::vector<Index> out;
        std::string word;
        while (is >> word) {
            char* end = nullptr;
            const long id = std::strtol(word.c_str(), &end, 10);
            if (*end != '\0' || id < 0 || id >= n)
                c.fail(key(name, "file"), "'" + word + "' in " + file.string() +
                                              " is not an element index (0 to " +
                                              std::to_string(n - 1) + ")");
            out.push_back(static_cast<Index>(id));
        }
        std::sort(out.begin(), out.end());
        out.erase(std::unique(out.begin(), out.end()), out.end());
        return out;
    }
    std::vector<Index> out;
    for (Index i = 0; i < n; ++i)
        if (in(i)) out.push_back(i);
    return out;
}

} // namespace

void check_case_sets(const CaseFile& c) {
    const std::vector<std::string>& builtin = builtin_sets();
    const std::vector<std::string> names = c.names("set");
    std::set<std::string> known(builtin.begin(), builtin.end());
    known.insert(names.begin(), names.end());
    const auto named = [&](const std::string& k, const std::string& set) {
        if (set.empty() || known.count(set)) return;
        std::string list;
        for (const auto& n : known)
            list += (list.empty() ? "" : ", ") + n;
        c.fail(k, "no set named '" + set + "' (sets: " + list + ")");
    };
    for (const char* k : {"damping.set", "micro.failure_set"})
        if (c.has(k)) named(k, c.string(k));
    for (const std::string& set : c.strings("thermal.fixed_sets"))
        named("thermal.fixed_sets", set);
    for (const char* table : {"condition", "measure"})
        for (const std::string& name : c.names(table)) {
            const std::string k = std::string(table) + "." + name + ".set";
            if (c.has(k)) named(k, c.string(k));
        }
    for (const std::string& name : names) {
        if (std::find(builtin.begin(), builtin.end(), name) != builtin.end())
            c.fail(key(name, c.has(key(name, "region")) ? "region" : "union"),
                   "'" + name + "' is a built-in set; give the set another name");
        const std::string op = combination_of(c, name);
        const bool has_region = !c.string(key(name, "region")).empty();
        if (has_region == !op.empty())
            throw InputError(c.file(), c.table_line("set." + name),
                             "set '" + name +
                                 "' needs either a region or one of union, "
                                 "intersection, difference");
        if (op.empty()) {
            const std::string region = c.string(key(name, "region"));
            const std::map<std::string, std::vector<const char*>> needs{
                {"box", {"min", "max"}},
                {"sphere", {"centre", "radius"}},
                {"cylinder", {"centre", "radius"}},
                {"half_space", {"point", "normal"}},
                {"boundary", {"part"}},
                {"ids", {"file"}}};
            if (const auto it = needs.find(region); it != needs.end())
                for (const char* k : it->second)
                    if (!c.has(key(name, k)))
                        c.fail(key(name, "region"),
                               "region '" + region + "' needs set." + name + "." + k);
            continue;
        }
        const auto parts = c.strings(key(name, op));
        if (parts.empty() || (op == "difference" && parts.size() < 2))
            c.fail(key(name, op), op == "difference" ? "expected a set and the sets to remove"
                                                     : "expected at least one set");
        for (const auto& p : parts)
            if (!known.count(p)) {
                std::string list;
                for (const auto& k : known)
                    list += (list.empty() ? "" : ", ") + k;
                c.fail(key(name, op), "no set named '" + p + "' (sets: " + list + ")");
            }
    }
    // No cycle among combinations.
    std::map<std::string, int> state; // 1 visiting, 2 done
    std::function<void(const std::string&)> visit = [&](const std::string& name) {
        if (state[name] == 2 || std::find(names.begin(), names.end(), name) == names.end()) return;
        const std::string op = combination_of(c, name);
        if (state[name] == 1) c.fail(key(name, op), "set '" + name + "' is defined through itself");
        state[name] = 1;
        if (!op.empty())
            for (const auto& p : c.strings(key(name, op)))
                visit(p);
        state[name] = 2;
    };
    for (const auto& name : names)
        visit(name);
}

void make_case_sets(const CaseFile& c, Body& body) {
    const std::vector<std::string> names = c.names("set");
    std::function<void(const std::string&)> make = [&](const std::string& name) {
        if (body.sets.has(name) || std::find(names.begin(), names.end(), name) == names.end())
            return;
        const std::string op = combination_of(c, name);
        std::vector<Index> out;
        if (op.empty()) {
            out = region_members(c, name, body);
        } else {
            const auto parts = c.strings(key(name, op));
            for (const auto& p : parts)
                make(p);
            out = body.sets.get(parts[0]);
            for (size_t k = 1; k < parts.size(); ++k) {
                const auto& b = body.sets.get(parts[k]);
                std::vector<Index> r;
                if (op == "union")
                    std::set_union(out.begin(), out.end(), b.begin(), b.end(),
                                   std::back_inserter(r));
                else if (op == "intersection")
                    std::set_intersection(out.begin(), out.end(), b.begin(), b.end(),
                                          std::back_inserter(r));
                else
                    std::set_difference(out.begin(), out.end(), b.begin(), b.end(),
                                        std::back_inserter(r));
                out = std::move(r);
            }
        }
        if (out.empty() && !c.boolean(key(name, "allow_empty")))
            c.fail(key(name, op.empty() ? "region" : op),
                   "set '" + name + "' is empty (set." + name + ".allow_empty = true accepts it)");
        body.sets.set(name, std::move(out));
    };
    for (const auto& name : names)
        make(name);
}

} // namespace abrade::core

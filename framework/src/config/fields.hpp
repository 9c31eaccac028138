#pragma once
// Field readers shared by the mission and run-config loaders, on top of Params.
#include <demir/config/params.hpp>
#include <demir/core/geometry.hpp>

#include <string>
#include <vector>

namespace demir::detail {

// > 0 and finite; `fallback` when absent. 0 and negatives alike get "expected a positive number".
double positive(const Params& p, const std::string& key, double fallback, const char* unit);
// [x, y] with both components > 0; `fallback` when absent.
Vec2 positive_vec2(const Params& p, const std::string& key, const Vec2& fallback);
// {position: [x, y], heading: rad}
Pose2 pose_of(const Params& p);
// The block's required `id`: a non-empty string without spaces or control characters, since
// ids end up in event logs, CSV columns and messages.
std::string id_of(const Params& p, const char* what);
// A string or a list of strings, as a sorted set; empty names refused.
std::vector<std::string> capability_set(const Params& p, const std::string& key);
// The elements of `key` when it is a list; empty when absent; refused when something else.
std::vector<Params> list_of(const Params& p, const std::string& key);
// For blocks open to keys read by someone else (a world model, agents): a key not in `known`
// is accepted unless it is a likely typo of a known one.
std::vector<InputError> near_miss_keys(const Params& p, const std::vector<std::string>& known);
// "a list", "a mapping"... for messages.
const char* kind_of(const Params& p);

}  // namespace demir::detail

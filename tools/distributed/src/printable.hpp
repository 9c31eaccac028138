#pragma once
// Peers' ids in the distributed tools' messages: the radio's printable form, cut at 64 bytes.
#include <demir/comms/printable_id.hpp>

namespace demir::distributed {

inline std::string printable(std::string_view id) { return comms::printable(id, 64); }

}  // namespace demir::distributed

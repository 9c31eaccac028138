#pragma once
// The agents' messages as C++ values (docs/protocol.md). The codec (codec.hpp) maps them to the
// protobuf wire form; agents and tests only ever see these structs.
#include <demir/core/export.hpp>

#include <cstdint>
#include <string>
#include <variant>
#include <vector>

namespace demir::protocol {

// Bumped when a field changes meaning; decoders refuse any other version.
inline constexpr std::uint32_t kProtocolVersion = 1;
// Larger payloads are refused before parsing: a status of a 1000-task mission is ~60 KiB.
inline constexpr std::size_t kMaxMessageBytes = 256 * 1024;
// A TaskInfo's saved execution state longer than this is left out when encoding (and dropped
// when decoding): the receiver starts that task afresh instead of the status growing unbounded.
inline constexpr std::size_t kMaxSavedStateBytes = 4 * 1024;

struct Announce {
  std::string task;
  std::uint64_t auction{0};
  int reqno{1};
  double cost{0.0};
  std::vector<std::string> members;
  double deadline{0.0};
  bool operator==(const Announce&) const = default;
};
struct Bid {
  std::string task;
  std::uint64_t auction{0};
  std::string auctioneer;
  double cost{0.0};
  bool busy{false};
  bool operator==(const Bid&) const = default;
};
struct Award {
  std::string task;
  std::uint64_t auction{0};
  std::vector<std::string> members;
  double cost{0.0};
  int reqno{1};
  bool operator==(const Award&) const = default;
};
struct Reply {
  std::string task;
  std::uint64_t auction{0};
  std::string auctioneer;
  bool accept{false};
  std::string reason;
  bool operator==(const Reply&) const = default;
};
struct Cancel {
  std::string task;
  std::uint64_t auction{0};
  std::string reason;
  bool operator==(const Cancel&) const = default;
};
struct Ready {
  std::string task;
  std::string leader;
  bool done{false};  // the member's share of the started task is done
  bool operator==(const Ready&) const = default;
};
struct Start {
  std::string task;
  std::vector<std::string> members;
  bool operator==(const Start&) const = default;
};
struct Stop {
  std::string task;
  std::vector<std::string> members;
  std::string reason;
  bool operator==(const Stop&) const = default;
};
struct Achieved {
  std::string task;
  std::vector<std::string> members;
  bool operator==(const Achieved&) const = default;
};
struct Failed {
  std::string task;
  std::vector<std::string> members;
  std::string reason;
  bool operator==(const Failed&) const = default;
};
struct ReqnoChange {
  std::string task;
  int reqno{1};
  int previous{1};
  bool operator==(const ReqnoChange&) const = default;
};
struct Yield {
  std::string task;
  std::string for_task;
  bool operator==(const Yield&) const = default;
};
struct TaskInfo {
  std::string id;
  int state{0};  // demir::TaskState
  double eta{0.0};
  double cost{0.0};
  int reqno{1};
  std::vector<std::string> members;
  std::string saved{};  // the sender's TaskExecution::save(), "" = none (at most kMaxSavedStateBytes)
  bool operator==(const TaskInfo&) const = default;
};
struct Status {
  double x{0.0}, y{0.0}, heading{0.0};
  std::string task;
  bool executing{false};
  std::vector<TaskInfo> tasks;
  // Tasks it knows achieved: entries achieved_from.. of the order it learned them (append-only).
  // A keepalive carries the entries learned since its last status, the whole list at least
  // every failure_timeout (docs/protocol.md, Status).
  std::vector<std::string> achieved;
  std::uint32_t achieved_from{0};
  bool operator==(const Status&) const = default;
};

// Another robot's message passed on over a radio that does not reach the whole team
// (docs/protocol.md, Relay): the original as it was encoded, so its sender, number and time
// stay its own. Never nested: a relay of a relay passes on the original with one hop more.
struct Relay {
  std::string message;    // the original's encoding (protocol::encode), checksum included
  std::string to;         // its addressee, "" = everyone (a broadcast)
  std::uint32_t hops{1};  // robots it went through, this one included
  bool operator==(const Relay&) const = default;
};

using Body = std::variant<Announce, Bid, Award, Reply, Cancel, Ready, Start, Stop, Achieved, Failed, ReqnoChange,
                          Yield, Status, Relay>;

struct Message {
  std::uint32_t protocol_version{kProtocolVersion};
  std::string sender;
  std::uint64_t seq{0};  // per sender, from 1; (sender, seq) identifies the message
  double time{0.0};      // s, simulated
  Body body;
  // Broadcasts only: per sender, from 1, counting its broadcasts alone, so that a receiver
  // (who never sees the unicasts to others) can tell from the gaps how many it lost. 0 = unicast.
  std::uint64_t cast{0};
  bool operator==(const Message&) const = default;
};

// Name of the body's type ("announce", "bid", ...), for logs and tests.
DEMIR_API const char* type_name(const Body& body);

}  // namespace demir::protocol

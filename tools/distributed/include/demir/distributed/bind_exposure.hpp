#pragma once
// Whether a control endpoint the world binds can be reached from other hosts. Without CURVE such
// a bind needs an explicit `--insecure` (docs/reliability.md, "Security model"): the CLI asks
// this before anything is bound.
#include <string>

namespace demir::distributed {

// "" for endpoints only this host reaches: ipc://, inproc://, and tcp:// on a loopback address
// (127.0.0.0/8, ::1, localhost, the interface lo). Anything else (tcp://*, another address or
// interface, a host name, another transport) is taken as reachable, and the reason is returned.
[[nodiscard]] std::string remote_exposure(const std::string& endpoint);

// The one-line refusal for an exposed `endpoint` without CURVE and without --insecure ("" = none
// needed). `command` is the command line's name for it ("demir world").
[[nodiscard]] std::string insecure_bind_refusal(const std::string& command, const std::string& endpoint, bool curve,
                                                bool insecure);

}  // namespace demir::distributed

#pragma once

#include <string>

namespace concord::lcmutil {

/// The default LCM URL: UDP multicast with ttl=0, so that nothing leaves the host.
inline constexpr const char* DEFAULT_LCM_URL = "udpm://239.255.76.67:7667?ttl=0";

/// The LCM URL every concord process uses: the environment variable LCM_DEFAULT_URL when it is set
/// and not empty, DEFAULT_LCM_URL otherwise. Pass it to lcm::LCM's constructor.
std::string lcm_url();

}  // namespace concord::lcmutil

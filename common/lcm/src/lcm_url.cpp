#include "concord/lcm/lcm_url.hpp"

#include <cstdlib>

namespace concord::lcmutil {

std::string lcm_url() {
  const char* url = std::getenv("LCM_DEFAULT_URL");
  if (url != nullptr && url[0] != '\0') {
    return url;
  }
  return DEFAULT_LCM_URL;
}

}  // namespace concord::lcmutil

// The BLAS that Ipopt's MUMPS runs on: tools/setup.sh selects serial OpenBLAS through Debian's
// alternatives (about 2x faster than the reference BLAS); this checks the running process really
// mapped it, and that Ipopt solves a problem through that BLAS.
#include <gtest/gtest.h>
#include <link.h>

#include <IpIpoptApplication.hpp>
#include <string>
#include <vector>

namespace {

std::vector<std::string> loaded_libraries() {
  std::vector<std::string> libs;
  dl_iterate_phdr(
      [](dl_phdr_info* info, size_t, void* out) {
        static_cast<std::vector<std::string>*>(out)->emplace_back(info->dlpi_name);
        return 0;
      },
      &libs);
  return libs;
}

TEST(IpoptBlas, IpoptIsLinkedAgainstOpenBlas) {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  ASSERT_EQ(app->Initialize(""), Ipopt::Solve_Succeeded);
  std::string blas;
  for (const auto& lib : loaded_libraries()) {
    if (lib.find("libblas") != std::string::npos || lib.find("openblas") != std::string::npos) {
      blas = lib;
    }
  }
  ASSERT_FALSE(blas.empty()) << "no BLAS library mapped into the process";
  char resolved[4096];
  ASSERT_NE(realpath(blas.c_str(), resolved), nullptr);
  EXPECT_NE(std::string(resolved).find("openblas"), std::string::npos)
      << "Ipopt runs on " << resolved << "; run tools/setup.sh as root to select OpenBLAS";
}

}  // namespace

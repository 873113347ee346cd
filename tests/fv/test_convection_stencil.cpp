// ConvectionScheme::stencil_terms(): fvm::div fills only the gradient entries a scheme declares,
// so a scheme must give the same correction when the undeclared entries are left at zero.
#include "vtank/fv/convection_scheme.hpp"

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace vtank::fv::test {
namespace {

TEST(ConvectionStencil, EverySchemeReadsOnlyTheEntriesItDeclares) {
  const std::vector<std::string> specs{
      "upwind",   "linear",     "central", "linear_upwind",    "blended 0.7", "van_leer", "minmod",
      "superbee", "van_albada", "mc",      "limited_linear 1", "gamma 1"};
  for (const auto &name : convection_schemes().names()) {
    EXPECT_TRUE(std::any_of(specs.begin(), specs.end(),
                            [&](const std::string &s) { return s.rfind(name, 0) == 0; }))
        << "scheme '" << name << "' is not covered by this test";
  }
  std::mt19937 rng(4242u);
  std::uniform_real_distribution<double> u(-2.0, 2.0), w(0.2, 0.8);
  for (const auto &spec : specs) {
    const auto scheme = make_convection_scheme(spec);
    const unsigned terms = scheme->stencil_terms();
    int differing = 0;
    for (int trial = 0; trial < 2000; ++trial) {
      FaceStencil full;
      full.phi_c = u(rng);
      full.phi_d = u(rng);
      full.grad_c_cd = u(rng);
      full.grad_c_f = u(rng);
      full.grad_d_f = u(rng);
      full.w_c = w(rng);
      FaceStencil part = full;
      if ((terms & FaceStencil::grad_cd) == 0U)
        part.grad_c_cd = 0.0;
      if ((terms & FaceStencil::grad_cf) == 0U)
        part.grad_c_f = 0.0;
      if ((terms & FaceStencil::grad_df) == 0U)
        part.grad_d_f = 0.0;
      differing += scheme->correction(full) != scheme->correction(part) ? 1 : 0;
    }
    EXPECT_EQ(differing, 0) << spec;
  }
  // linear_upwind declares ∇φ_C·(x_f − x_C) only, and its correction is exactly that entry.
  const auto lu = make_convection_scheme("linear_upwind");
  EXPECT_EQ(lu->stencil_terms(), unsigned{FaceStencil::grad_cf});
  FaceStencil s;
  s.grad_c_f = 0.375;
  EXPECT_EQ(lu->correction(s), 0.375);
}

} // namespace
} // namespace vtank::fv::test

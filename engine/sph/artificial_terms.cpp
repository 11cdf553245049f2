#include "engine/sph/artificial_terms.hpp"

namespace mdsph::sph {

void ArtificialTerms::add_viscosity_params(ParamSchema& schema, double alpha, double beta,
                                           const std::string& pairs) {
  const std::string what =
      pairs.empty() ? std::string("artificial viscosity") : "artificial viscosity of " + pairs;
  const std::string off = pairs.empty() ? " (0 = off)" : "";
  schema.push_back(p_real("alpha", alpha, 0.0, 10.0, "", what + ", linear term" + off));
  schema.push_back(p_real("beta", beta, 0.0, 10.0, "", what + ", quadratic term" + off));
}

void ArtificialTerms::add_stress_params(ParamSchema& schema, const std::string& pairs,
                                        const std::string& note) {
  schema.push_back(p_bool("artificial_stress", true,
                          pairs.empty() ? std::string("Gray-Monaghan artificial stress against "
                                                      "tensile instability")
                                        : "Gray-Monaghan artificial stress on " + pairs +
                                              (note.empty() ? "" : " (" + note + ")")));
  schema.push_back(p_real("eps_as", 0.3, 0.0, 1.0, "", "artificial stress factor epsilon"));
  schema.push_back(p_real("n_as", 4.0, 1.0, 10.0, "",
                          pairs.empty() ? "artificial stress exponent n of f_ij = W(r)/W(dp)"
                                        : "artificial stress "
                                          "exponent n"));
}

ArtificialTerms ArtificialTerms::from_params(const ParamTable& p, bool with_stress) {
  ArtificialTerms a;
  a.alpha = p.get_real("alpha");
  a.beta = p.get_real("beta");
  if (with_stress) {
    a.stress = p.get_bool("artificial_stress");
    a.eps = p.get_real("eps_as");
    a.n = p.get_real("n_as");
  }
  return a;
}

}  // namespace mdsph::sph

// The smooth power-limit penalty of paper III.E, with z defined so that z > 0 exactly when
// the limit is exceeded (the paper's z = sqrt(P_lin^2 + P_rot^2) - (P_avail - P_cons)
// counts motion power twice; what must hold is P_cons <= P_avail):
//
//   z = P_cons - P_limit
//   SP(z) = ln(1 + e^(kappa z)) / kappa,   sigma(x) = 1 / (1 + e^-x)
//   J_P = w_E SP(z)^2,   dJ_P/dz = 2 w_E SP(z) sigma(kappa z)
//
// Evaluated without overflow for any kappa z (no exp of a large positive number).
#pragma once

namespace rtgnav::power {

double softplus(double z, double kappa);
double logistic(double x);  // sigma

struct Penalty {
  double value;        // J_P
  double derivative;   // dJ_P/dz
};

// Throws std::invalid_argument for kappa <= 0, weight < 0, or a non-finite z.
Penalty power_limit_penalty(double consumed_w, double limit_w, double weight, double kappa);

}  // namespace rtgnav::power

#pragma once
// Eigen's sparse LDL^T (SimplicialLDLT, in an AMD-based order) in the place of HSL's MA27 under
// Debian's Ipopt 3.11, for the NMPC's small KKT systems.
//
// Debian's Ipopt links MUMPS only and ships none of the headers a custom linear solver
// needs; it does load MA27 at run time through its linear-solver loader, whose
// LSL_setMA27() takes the four MA27 routines as function pointers. install_eigen_ldlt_as_ma27()
// hands it these; an Ipopt with `linear_solver ma27` then factorises with Eigen (every one
// in the process: HSL's own MA27 can then not be used). The factors live in the arrays
// Ipopt gives MA27 (A and IW); between calls this file keeps only scratch space and the
// constraint-row count below.
//
// Without pivoting, an LDL^T of a KKT system [H, J^T; J, 0] is only as good as its order:
// a constraint row taken before the primal rows it touches has a pivot of 0 (or Ipopt's
// tiny -delta_c), and its neighbours then 1/delta_c. The order is therefore AMD's with each
// constraint row moved to just after the last primal row it touches; Ipopt puts the m
// constraint rows last in its augmented system ([x, s | c, d]), and the caller says how
// many there are (set_eigen_ldlt_constraint_rows). A zero or tiny pivot is reported as
// "singular" (Ipopt then perturbs the system); the inertia is the signs of D, exact by
// Sylvester's law whenever the factorisation exists.

namespace rtgnav::nmpc {

/// Makes Ipopt's `linear_solver ma27` run Eigen's LDL^T (once per process; later calls do
/// nothing). Other Ipopt users of the process keep their own linear_solver setting.
void install_eigen_ldlt_as_ma27();

/// The number of constraint rows (Ipopt's m: the last rows of its augmented system) of the
/// problems this thread solves next; 0 (the default) orders by AMD alone. Read by each
/// analysis (MA27AD, which Ipopt 3.11 calls at the start of every optimisation); kept for
/// the thread until set again.
void set_eigen_ldlt_constraint_rows(int rows);

// MA27's four routines, as Ipopt 3.11 calls them (Fortran conventions: everything by
// reference, 1-based indices, INFO of 20). Public for the tests.
extern "C" {
void rtgnav_ma27id(int* icntl, double* cntl);
void rtgnav_ma27ad(int* n, int* nz, const int* irn, const int* icn, int* iw, int* liw, int* ikeep, int* iw1,
                   int* nsteps, int* iflag, int* icntl, double* cntl, int* info, double* ops);
void rtgnav_ma27bd(int* n, int* nz, const int* irn, const int* icn, double* a, int* la, int* iw, int* liw,
                   int* ikeep, int* nsteps, int* maxfrt, int* iw1, int* icntl, double* cntl, int* info);
void rtgnav_ma27cd(int* n, double* a, int* la, int* iw, int* liw, double* w, int* maxfrt, double* rhs, int* iw1,
                   int* nsteps, int* icntl, double* cntl);
}

}  // namespace rtgnav::nmpc

// What keeps a SuiteSparse factorization's bits independent of the heap and
// of threads (docs/reliability.md, "Bits that do not depend on the heap").
//
// The heap: SPQR's Householder vectors come from LAPACK's dlarfg, which takes
// a column's norm by the BLAS' dnrm2, and ATLAS's dnrm2 (Debian's default
// BLAS) sums in an order that depends on the column's address modulo 32
// bytes. malloc guarantees 16, so whether a front started at 0 or at 16
// modulo 32 was decided by what the process had allocated and freed before
// (earlier runs, other threads, glibc's moving mmap threshold): two identical
// spqr runs in one process differed by 2e-15. With every SuiteSparse block at
// a multiple of 64 bytes, each column's address modulo 64 follows from the
// matrix's structure alone.
//
// The threads: a threaded BLAS splits its sums by thread. OpenBLAS, where it
// is the BLAS, is held at one thread; ATLAS (libatlas.so) and the reference
// BLAS are serial. SPQR's own TBB tasks stay off (SPQR_grain at its default 1).
#pragma once

namespace tvsolve::suitesparse {

// Installs 64-byte aligned allocation functions in SuiteSparse_config, once
// per process. Its blocks are released by plain free(), which free_func stays,
// so blocks that another SuiteSparse user allocated before are released as
// before. Leaves SuiteSparse_config alone where the host program installed its
// own functions.
void align_suitesparse_memory();

// Whether SuiteSparse's blocks are now aligned (false where the host program
// had installed its own allocator).
bool suitesparse_memory_aligned();

// Both of the above, and OpenBLAS at one thread if it is this process' BLAS:
// what every Common does before its first call into SuiteSparse. (Not done at
// registration: a program that only loads tvsolve keeps its BLAS threads.)
void make_suitesparse_reproducible();

}  // namespace tvsolve::suitesparse

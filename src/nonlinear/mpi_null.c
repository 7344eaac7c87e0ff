/* src/nonlinear/mpi_null.c — the MPI names that an MPI-built SUNDIALS core refers to, for the
 * library's private serial copy of KINSOL (configure --with-sundials-link=static).
 *
 * Why: Debian builds SUNDIALS 7 with MPI, so libsundials_core.so.7 needs libmpi.so.40, and
 * loading Open MPI (UCX, PMIx, hwloc, libfabric: 43 libraries, UCX's constructor patching
 * mmap) costs some 170 ms before main and rewrites the process's memory hooks.  A serial
 * KINSOL solve passes SUN_COMM_NULL, and SUNDIALS then never calls MPI: these functions are
 * only reached through a real communicator, which this library never creates.  They are
 * linked into one relocatable object with the distribution's static SUNDIALS archives and
 * made local there (src/nonlinear/private-sundials.sh), so no MPI or SUNDIALS name escapes the
 * library and a program's own MPI is untouched.  doc/validation.md has the measurements.
 *
 * No <mpi.h> here: the objects' types are MPI's own (Open MPI's predefined handles) and
 * only their addresses are used; the functions take the handles as pointers, which is how
 * the x86-64 and AArch64 calling conventions pass both Open MPI's and MPICH's handles.
 */
#include <stdlib.h>

/* Prototypes for -Wmissing-prototypes; the real ones are MPI's. */
int MPI_Abort(void *comm, int code);
int MPI_Comm_dup(void *comm, void *newcomm);
int MPI_Comm_free(void *comm);
int MPI_Comm_rank(void *comm, int *rank);
int MPI_Comm_size(void *comm, int *size);
int MPI_Op_create(void *fn, int commute, void *op);
int MPI_Op_free(void *op);
int MPI_Reduce(const void *s, void *r, int n, void *t, void *op, int root, void *comm);
int MPI_Type_commit(void *t);
int MPI_Type_create_resized(void *t, long lb, long extent, void *newtype);
int MPI_Type_create_struct(int n, const int *len, const long *disp, void *types, void *newtype);
int MPI_Type_free(void *t);
int MPI_Type_get_extent(void *t, long *lb, long *extent);

/* Open MPI's predefined handles (MPI_COMM_NULL is &ompi_mpi_comm_null): storage of their
 * padded size, so that an address comparison is all that can ever touch them. */
_Alignas(64) char ompi_mpi_comm_null[512], ompi_mpi_double[512], ompi_mpi_long[512];

/* MPI_ERR_COMM in both implementations' numbering is 5; never returned in a serial solve. */
enum { NULL_MPI_ERR_COMM = 5 };

int MPI_Abort(void *comm, int code) { (void)comm, (void)code; abort(); }
int MPI_Comm_dup(void *comm, void *newcomm) { (void)comm, (void)newcomm; return NULL_MPI_ERR_COMM; }
int MPI_Comm_free(void *comm) { (void)comm; return NULL_MPI_ERR_COMM; }
int MPI_Comm_rank(void *comm, int *rank) { (void)comm; *rank = 0; return NULL_MPI_ERR_COMM; }
int MPI_Comm_size(void *comm, int *size) { (void)comm; *size = 1; return NULL_MPI_ERR_COMM; }
int MPI_Op_create(void *fn, int commute, void *op) { (void)fn, (void)commute, (void)op; return NULL_MPI_ERR_COMM; }
int MPI_Op_free(void *op) { (void)op; return NULL_MPI_ERR_COMM; }
int MPI_Reduce(const void *s, void *r, int n, void *t, void *op, int root, void *comm) {
  (void)s, (void)r, (void)n, (void)t, (void)op, (void)root, (void)comm;
  return NULL_MPI_ERR_COMM;
}
int MPI_Type_commit(void *t) { (void)t; return NULL_MPI_ERR_COMM; }
int MPI_Type_create_resized(void *t, long lb, long extent, void *newtype) {
  (void)t, (void)lb, (void)extent, (void)newtype;
  return NULL_MPI_ERR_COMM;
}
int MPI_Type_create_struct(int n, const int *len, const long *disp, void *types, void *newtype) {
  (void)n, (void)len, (void)disp, (void)types, (void)newtype;
  return NULL_MPI_ERR_COMM;
}
int MPI_Type_free(void *t) { (void)t; return NULL_MPI_ERR_COMM; }
int MPI_Type_get_extent(void *t, long *lb, long *extent) { (void)t, (void)lb, (void)extent; return NULL_MPI_ERR_COMM; }

/* eigen_slepc_none.c — eigen_slepc.h in the girder command and library without SLEPc: the
 * distributed path reports that it is missing. girder-mpi (meson option slepc) links
 * eigen_slepc.c in its place. */
#include "girder/eigen_slepc.h"

#include "girder/error.h"

int gdr_slepc_available(void)
{
  return 0;
}

int gdr_slepc_ranks(void)
{
  return 1;
}

int gdr_slepc_start(void)
{
  GDR_CHECK(0, GDR_ERR_UNSUPPORTED,
            "the distributed frequency solve is in girder-mpi (built with meson's slepc option "
            "when petsc-dev, slepc-dev, libmumps-dev and libopenmpi-dev are installed), not in "
            "this girder");
  return 0;
}

int gdr_slepc_init(void) { return 0; }

void gdr_slepc_serve(void) {}

int gdr_eigen_slepc_solve(const gdr_model *model, const gdr_dofmap *map, int lumped,
                          const gdr_eigen_opts *o, gdr_eigen_result **out, double *mr,
                          double total[3])
{
  (void)model;
  (void)map;
  (void)lumped;
  (void)o;
  (void)mr;
  (void)total;
  *out = NULL;
  GDR_CALL(gdr_slepc_start());
  return 0;
}

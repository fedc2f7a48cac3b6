/* The launcher's floor for bench/sweep_scaling.sh: an MPI program that does nothing but start
 * (MPI_Init_thread with MPI_THREAD_MULTIPLE, as cac's plugin does), meet (MPI_Barrier) and end
 * (MPI_Finalize); each rank prints how long each part took. `mpirun -np 2` of it, timed from
 * outside, is what no MPI sweep can go below. */
#include <mpi.h>
#include <stdio.h>
#include <time.h>

static double now(void) {
  struct timespec t;
  clock_gettime(CLOCK_MONOTONIC, &t);
  return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(void) {
  const double t0 = now();
  int provided = 0;
  int rank = 0;
  MPI_Init_thread(NULL, NULL, MPI_THREAD_MULTIPLE, &provided);
  const double t1 = now();
  MPI_Comm_rank(MPI_COMM_WORLD, &rank);
  MPI_Barrier(MPI_COMM_WORLD);
  const double t2 = now();
  MPI_Finalize();
  const double t3 = now();
  printf("rank %d: MPI_Init_thread %.3f s, MPI_Barrier %.3f s, MPI_Finalize %.3f s\n", rank,
         t1 - t0, t2 - t1, t3 - t2);
  return 0;
}

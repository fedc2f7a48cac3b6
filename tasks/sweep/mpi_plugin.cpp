// libcac_mpi.so: the sweep's MPI calls behind the C table of mpi_transport.h. The only code that
// includes mpi.h and links the MPI library; `cac` loads it only under mpirun or srun.
#include <mpi.h>

#include <cstdlib>
#include <cstring>

#include "cac/tasks/sweep/mpi_transport.h"

namespace {

MPI_Datatype datatype(int type) { return type == kCacMpiInt64 ? MPI_INT64_T : MPI_BYTE; }

int result(int rc) { return rc == MPI_SUCCESS ? 0 : 1; }

// Open MPI 4.1 picks its point-to-point layer by trying each: Debian's build tries the layers
// meant for a network (cm with its back ends, UCX) before shared memory, which costs about
// 0.2 s of MPI_Init on a machine without such a network: a tiny sweep's whole trial time. When
// mpirun put every rank on this node, ob1 over shared memory carries the sweep's few small
// messages as well, so it is asked for directly, unless the user chose one (`mpirun --mca pml
// X` and OMPI_MCA_pml both arrive as that variable, and win). Other MPI libraries read no
// OMPI_ variable.
void prefer_local_pml() {
  const char* size = std::getenv("OMPI_COMM_WORLD_SIZE");
  const char* local = std::getenv("OMPI_COMM_WORLD_LOCAL_SIZE");
  if (size == nullptr || local == nullptr || std::strcmp(size, local) != 0) return;
  if (std::getenv("OMPI_MCA_pml") != nullptr) return;
  setenv("OMPI_MCA_pml", "ob1", /*overwrite=*/0);
}

int init(int* rank, int* size) {
  prefer_local_pml();
  int provided = 0;
  if (MPI_Init_thread(nullptr, nullptr, MPI_THREAD_MULTIPLE, &provided) != MPI_SUCCESS) {
    return kCacMpiInitFailed;
  }
  MPI_Comm_rank(MPI_COMM_WORLD, rank);
  MPI_Comm_size(MPI_COMM_WORLD, size);
  if (provided < MPI_THREAD_MULTIPLE) {
    MPI_Finalize();
    return kCacMpiNoThreadMultiple;
  }
  return 0;
}

int finalize() { return result(MPI_Finalize()); }

int broadcast(void* data, int count, int type) {
  return result(MPI_Bcast(data, count, datatype(type), 0, MPI_COMM_WORLD));
}

int send(const void* data, int count, int type, int dest, int tag) {
  return result(MPI_Send(data, count, datatype(type), dest, tag, MPI_COMM_WORLD));
}

}  // namespace

// An MPI_Request on the heap: its type is the MPI library's (a pointer in Open MPI, an int in
// MPICH), so the table passes it only by this opaque pointer.
struct CacMpiRequest {
  MPI_Request request = MPI_REQUEST_NULL;
};

namespace {

int isend(const void* data, int count, int type, int dest, int tag, CacMpiRequest** request) {
  auto* r = new CacMpiRequest;
  if (MPI_Isend(data, count, datatype(type), dest, tag, MPI_COMM_WORLD, &r->request) !=
      MPI_SUCCESS) {
    delete r;
    *request = nullptr;
    return 1;
  }
  *request = r;
  return 0;
}

int test(CacMpiRequest* request, int* done) {
  const int rc = MPI_Test(&request->request, done, MPI_STATUS_IGNORE);
  if (rc == MPI_SUCCESS && *done != 0) delete request;
  return result(rc);
}

int wait(CacMpiRequest* request) {
  const int rc = MPI_Wait(&request->request, MPI_STATUS_IGNORE);
  delete request;
  return result(rc);
}

int iprobe(int source, int tag, int type, int* found, int* sender, int* count) {
  MPI_Status st;
  const int from = source == kCacMpiAnySource ? MPI_ANY_SOURCE : source;
  if (MPI_Iprobe(from, tag, MPI_COMM_WORLD, found, &st) != MPI_SUCCESS) return 1;
  if (*found == 0) return 0;
  *sender = st.MPI_SOURCE;
  return result(MPI_Get_count(&st, datatype(type), count));
}

int recv(void* data, int count, int type, int source, int tag) {
  return result(
      MPI_Recv(data, count, datatype(type), source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE));
}

constexpr CacMpiTransport kTransport{
    kCacMpiTransportVersion, init, finalize, broadcast, send, isend, test, wait, iprobe, recv};

}  // namespace

extern "C" __attribute__((visibility("default"))) const CacMpiTransport* cac_mpi_transport() {
  return &kTransport;
}

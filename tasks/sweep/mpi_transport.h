// The C ABI between the sweep's MPI code (sweep_mpi.cpp) and the plugin libcac_mpi.so
// (mpi_plugin.cpp), the only code that includes mpi.h: the `cac` binary links no MPI library
// and loads the plugin only when mpirun or srun started it (docs/sweep.md, "Clusters").
#pragma once

#include <cstdint>

// Raised whenever a member changes meaning or the table changes layout: the binary refuses a
// plugin of another version rather than calling through a table it does not know.
inline constexpr std::int32_t kCacMpiTransportVersion = 1;
// The one symbol the plugin exports: `const CacMpiTransport* cac_mpi_transport()`.
inline constexpr const char* kCacMpiTransportSymbol = "cac_mpi_transport";

// The element types of messages (MPI_BYTE, MPI_INT64_T). Counts are in elements.
inline constexpr int kCacMpiBytes = 0;
inline constexpr int kCacMpiInt64 = 1;
// `source` of iprobe: any rank (MPI_ANY_SOURCE).
inline constexpr int kCacMpiAnySource = -1;
// What init returns besides 0 (every other call returns 0 on success, 1 on failure).
inline constexpr int kCacMpiInitFailed = 1;
inline constexpr int kCacMpiNoThreadMultiple = 2;

// Plain data and C linkage only, so that a plugin built by another compiler fits.
extern "C" {

struct CacMpiRequest;  // an MPI_Request, owned by the plugin

struct CacMpiTransport {
  std::int32_t version;  // kCacMpiTransportVersion of the plugin
  // MPI_Init_thread with MPI_THREAD_MULTIPLE, then this process' rank and the world's size.
  // Without thread support the plugin finalises MPI again and returns
  // kCacMpiNoThreadMultiple.
  int (*init)(int* rank, int* size);
  int (*finalize)();
  // MPI_Bcast of `count` elements from rank 0 on MPI_COMM_WORLD.
  int (*broadcast)(void* data, int count, int type);
  // MPI_Send (blocking) and MPI_Isend; an isend's request is freed by test (when done) or wait.
  int (*send)(const void* data, int count, int type, int dest, int tag);
  int (*isend)(const void* data, int count, int type, int dest, int tag, CacMpiRequest** request);
  int (*test)(CacMpiRequest* request, int* done);
  int (*wait)(CacMpiRequest* request);
  // MPI_Iprobe: whether a message from `source` on `tag` waits; if so its sender and its count
  // of `type` elements.
  int (*iprobe)(int source, int tag, int type, int* found, int* sender, int* count);
  // MPI_Recv of `count` elements from `source` on `tag`.
  int (*recv)(void* data, int count, int type, int source, int tag);
};

// The entry point of the plugin.
using CacMpiTransportFn = const CacMpiTransport* (*)();
}

// The C interface of libdta_mpi.so, the plugin that holds every MPI call of dta
// (docs/model.md#distributed-runs). dta does not link MPI: it loads the plugin with dlopen
// only when it runs under an MPI launcher or is asked to (benchmarks/mpi_transport.h), so a
// program that never uses MPI does not pay for loading its libraries.
//
// Every function returns 0 on success; on failure a non-zero code, and dta_mpi_error() gives
// the text. All calls come from the thread that called dta_mpi_init.
#pragma once

#ifdef __cplusplus
extern "C" {
#endif

// the version of this interface; the loader refuses a plugin of another
#define DTA_MPI_API_VERSION 1
int dta_mpi_api_version(void);

// MPI_Init_thread (MPI_THREAD_FUNNELED): this process's rank and the job's size
int dta_mpi_init(int* rank, int* size);
// a blocking send of `len` bytes to rank `to`
int dta_mpi_send(int to, const char* data, long long len);
// whether a message waits for this rank: 1 (with its sender and length), 0 (none), < 0 (error)
int dta_mpi_probe(int* from, long long* len);
// receives the message `dta_mpi_probe` announced from `from` into `data` (`len` bytes)
int dta_mpi_recv(int from, char* data, long long len);
// MPI_Finalize
int dta_mpi_finalize(void);
// MPI_Abort on the whole job with exit code `code`; does not return
void dta_mpi_abort(int code);
// the text of the last failure of this thread
const char* dta_mpi_error(void);

#ifdef __cplusplus
}
#endif

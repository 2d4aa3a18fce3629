// libdta_mpi.so: the C interface of benchmarks/mpi_plugin_api.h over MPI
// (docs/model.md#distributed-runs).
#include <mpi.h>

#include <climits>
#include <cstdio>
#include <cstring>

#include "benchmarks/mpi_plugin_api.h"

namespace {

// every message of dta has this tag
constexpr int kTag = 7001;

thread_local char last_error[512] = "";

int fail(const char* what, int code) {
  char text[MPI_MAX_ERROR_STRING] = "";
  int len = 0;
  if (MPI_Error_string(code, text, &len) != MPI_SUCCESS)
    std::snprintf(text, sizeof text, "MPI error %d", code);
  std::snprintf(last_error, sizeof last_error, "%s: %s", what, text);
  return code == 0 ? -1 : code;
}

int fail_text(const char* text) {
  std::snprintf(last_error, sizeof last_error, "%s", text);
  return -1;
}

}  // namespace

extern "C" {

int dta_mpi_api_version(void) { return DTA_MPI_API_VERSION; }

int dta_mpi_init(int* rank, int* size) {
  int provided = 0;
  int rc = MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  if (rc != MPI_SUCCESS) return fail("MPI_Init_thread", rc);
  if (provided < MPI_THREAD_FUNNELED)
    return fail_text("MPI_Init_thread: the library does not allow threads (FUNNELED)");
  // failures come back as codes, so dta can name them instead of the library ending the job
  MPI_Comm_set_errhandler(MPI_COMM_WORLD, MPI_ERRORS_RETURN);
  if ((rc = MPI_Comm_rank(MPI_COMM_WORLD, rank)) != MPI_SUCCESS) return fail("MPI_Comm_rank", rc);
  if ((rc = MPI_Comm_size(MPI_COMM_WORLD, size)) != MPI_SUCCESS) return fail("MPI_Comm_size", rc);
  return 0;
}

int dta_mpi_send(int to, const char* data, long long len) {
  if (len < 0 || len > INT_MAX) return fail_text("MPI_Send: a message longer than 2 GiB");
  const int rc = MPI_Send(data, static_cast<int>(len), MPI_BYTE, to, kTag, MPI_COMM_WORLD);
  return rc == MPI_SUCCESS ? 0 : fail("MPI_Send", rc);
}

int dta_mpi_probe(int* from, long long* len) {
  int flag = 0;
  MPI_Status status;
  int rc = MPI_Iprobe(MPI_ANY_SOURCE, kTag, MPI_COMM_WORLD, &flag, &status);
  if (rc != MPI_SUCCESS) return fail("MPI_Iprobe", rc);
  if (!flag) return 0;
  int count = 0;
  if ((rc = MPI_Get_count(&status, MPI_BYTE, &count)) != MPI_SUCCESS)
    return fail("MPI_Get_count", rc);
  *from = status.MPI_SOURCE;
  *len = count;
  return 1;
}

int dta_mpi_recv(int from, char* data, long long len) {
  if (len < 0 || len > INT_MAX) return fail_text("MPI_Recv: a message longer than 2 GiB");
  const int rc = MPI_Recv(data, static_cast<int>(len), MPI_BYTE, from, kTag, MPI_COMM_WORLD,
                          MPI_STATUS_IGNORE);
  return rc == MPI_SUCCESS ? 0 : fail("MPI_Recv", rc);
}

int dta_mpi_finalize(void) {
  const int rc = MPI_Finalize();
  return rc == MPI_SUCCESS ? 0 : fail("MPI_Finalize", rc);
}

void dta_mpi_abort(int code) { MPI_Abort(MPI_COMM_WORLD, code); }

const char* dta_mpi_error(void) { return last_error; }

}  // extern "C"

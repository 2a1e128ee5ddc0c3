// LD_PRELOAD shim for the fault-injection suite: makes the writes of one
// process fail the way a sick disk does, without needing a full disk.
//   CLR_FAULT_DIR   only files created under this directory are affected
//   CLR_FAULT_MODE  enospc-after:N  write() fails with ENOSPC once N bytes are written
//                   short-writes    every write() takes at most 7 bytes (must still succeed)
//                   eio-fsync       fsync() fails with EIO
//                   eio-close       close() fails with EIO (the descriptor is closed)
//                   exdev-rename    rename() into the directory fails with EXDEV
//                   kill-after:N    the process SIGKILLs itself once N bytes are written
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <sys/types.h>
#include <unistd.h>

#define MAX_FD 4096
static char tracked[MAX_FD];
static long long written;

static const char* mode(void) {
  const char* m = getenv("CLR_FAULT_MODE");
  return m ? m : "";
}

static long long mode_number(const char* prefix) {
  size_t n = strlen(prefix);
  return strncmp(mode(), prefix, n) == 0 ? atoll(mode() + n) : -1;
}

static int under_fault_dir(const char* path) {
  const char* dir = getenv("CLR_FAULT_DIR");
  return dir && path && strncmp(path, dir, strlen(dir)) == 0;
}

static void track(int fd, const char* path, int flags) {
  if (fd >= 0 && fd < MAX_FD)
    tracked[fd] = under_fault_dir(path) && (flags & (O_WRONLY | O_RDWR)) && (flags & (O_CREAT | __O_TMPFILE));
}

#define OPEN_WRAPPER(name)                                                                                             \
  int name(const char* path, int flags, ...) {                                                                         \
    static int (*real)(const char*, int, ...);                                                                         \
    if (!real)                                                                                                         \
      real = (int (*)(const char*, int, ...))dlsym(RTLD_NEXT, #name);                                                  \
    va_list ap;                                                                                                        \
    va_start(ap, flags);                                                                                               \
    mode_t m = (mode_t)va_arg(ap, int);                                                                                \
    va_end(ap);                                                                                                        \
    int fd = real(path, flags, m);                                                                                     \
    track(fd, path, flags);                                                                                            \
    return fd;                                                                                                         \
  }
OPEN_WRAPPER(open)
OPEN_WRAPPER(open64)

ssize_t write(int fd, const void* buf, size_t count) {
  static ssize_t (*real)(int, const void*, size_t);
  if (!real)
    real = (ssize_t(*)(int, const void*, size_t))dlsym(RTLD_NEXT, "write");
  if (fd < 0 || fd >= MAX_FD || !tracked[fd])
    return real(fd, buf, count);
  long long limit = mode_number("enospc-after:"), kill_at = mode_number("kill-after:");
  if (kill_at >= 0 && written + (long long)count > kill_at) {
    real(fd, buf, (size_t)(kill_at - written)); // part of the file is on disk, then the kill
    raise(SIGKILL);
  }
  if (limit >= 0 && written >= limit) {
    errno = ENOSPC;
    return -1;
  }
  if (limit >= 0 && written + (long long)count > limit)
    count = (size_t)(limit - written); // a short write first, as a filling disk gives
  if (strcmp(mode(), "short-writes") == 0 && count > 7)
    count = 7;
  ssize_t n = real(fd, buf, count);
  if (n > 0)
    written += n;
  return n;
}

int fsync(int fd) {
  static int (*real)(int);
  if (!real)
    real = (int (*)(int))dlsym(RTLD_NEXT, "fsync");
  if (fd >= 0 && fd < MAX_FD && tracked[fd] && strcmp(mode(), "eio-fsync") == 0) {
    errno = EIO;
    return -1;
  }
  return real(fd);
}

int close(int fd) {
  static int (*real)(int);
  if (!real)
    real = (int (*)(int))dlsym(RTLD_NEXT, "close");
  int was_tracked = fd >= 0 && fd < MAX_FD && tracked[fd];
  if (fd >= 0 && fd < MAX_FD)
    tracked[fd] = 0;
  int r = real(fd);
  if (was_tracked && r == 0 && strcmp(mode(), "eio-close") == 0) {
    errno = EIO;
    return -1;
  }
  return r;
}

int rename(const char* from, const char* to) {
  static int (*real)(const char*, const char*);
  if (!real)
    real = (int (*)(const char*, const char*))dlsym(RTLD_NEXT, "rename");
  if (under_fault_dir(to) && strcmp(mode(), "exdev-rename") == 0) {
    errno = EXDEV;
    return -1;
  }
  return real(from, to);
}

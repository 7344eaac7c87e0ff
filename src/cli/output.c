/* src/cli/output.c — the -o output of the command-line tool.
 *
 * Where -o sends the report.  A regular file or a new path is replaced
 * atomically: the report goes to a temporary file beside it, which is renamed
 * into place only when complete, so a failed run leaves no file or the old
 * one.  Everything else is treated as a shell redirection would treat it, so
 * that the node itself survives: a symbolic link is followed to its target
 * (a dangling one creates the target), and a pipe or device is opened and
 * written directly, never renamed over.  The target is examined before the
 * solve (a bad -o fails at once, not after a long solve) and written after
 * it, the whole report at once. */
#include "config.h"

#include <errno.h>
#include <fcntl.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <time.h>
#include <unistd.h>

#include "cli/cli.h"
#include "cli/output.h"

static void output_fail(const output *o, const char *what, int err) {
  fprintf(stderr, "%s: %s: %s%s%s\n", prog, o->name, what ? what : "", what ? ": " : "", strerror(err));
}

/* Directory part of path ("." for a bare name), malloc'd. */
static char *dir_of(const char *path) {
  const char *slash = strrchr(path, '/');
  if (!slash) return strdup(".");
  if (slash == path) return strdup("/");
  return strndup(path, (size_t)(slash - path));
}

/* Follow the symbolic links of the last component of path, as open(2) would. */
static char *follow_links(const char *path, struct stat *st, int *exists, int *err) {
  char *cur = strdup(path);
  for (int hops = 0; cur; hops++) {
    if (lstat(cur, st) != 0) {
      if (errno == ENOENT) {
        *exists = 0;
        return cur;
      }
      *err = errno;
      break;
    }
    if (!S_ISLNK(st->st_mode)) {
      *exists = 1;
      return cur;
    }
    if (hops >= 40) {
      *err = ELOOP;
      break;
    }
    char link[4096];
    ssize_t len = readlink(cur, link, sizeof link - 1);
    if (len < 0 || (size_t)len >= sizeof link - 1) {
      *err = len < 0 ? errno : ENAMETOOLONG;
      break;
    }
    link[len] = '\0';
    char *next;
    if (link[0] == '/' || !strchr(cur, '/')) {
      next = strdup(link);
    } else {
      char *dir = dir_of(cur);
      next = dir ? malloc(strlen(dir) + (size_t)len + 2) : NULL;
      if (next) sprintf(next, "%s/%s", dir, link);
      free(dir);
    }
    free(cur);
    cur = next;
  }
  if (!cur) *err = ENOMEM;
  free(cur);
  return NULL;
}

/* Create the temporary file beside o->target; -1 with errno set on failure. */
static int make_temp(const output *o, char **tmp) {
  size_t n = strlen(o->target) + 16;
  if (!(*tmp = malloc(n))) return -1;
  snprintf(*tmp, n, "%s.tmpXXXXXX", o->target);
  int fd = mkstemp(*tmp);
  if (fd < 0) {
    int e = errno;
    free(*tmp);
    *tmp = NULL;
    errno = e;
  }
  return fd;
}

static void report_temp_failure(const output *o, int err) {
  if (!o->exists) {
    output_fail(o, "cannot create output file", err);
    return;
  }
  char *dir = dir_of(o->target), what[4200];
  snprintf(what, sizeof what, "cannot be replaced: no file can be created beside it in %s",
           dir ? dir : "its directory");
  output_fail(o, what, err);
  free(dir);
}

int output_plan(output *o, const char *path) {
  memset(o, 0, sizeof *o);
  o->kind = OUT_STDOUT;
  o->name = path;
  if (!path || !strcmp(path, "-")) return 0;
  if (!path[0]) {
    fprintf(stderr, "%s: -o '': the output file name is empty\n", prog);
    return -1;
  }
  int err = 0;
  struct stat lst;
  if (lstat(path, &lst) == 0 && S_ISLNK(lst.st_mode) && stat(path, &o->st) == 0) {
    /* A link that resolves is judged by what the kernel reaches through it,
     * which also covers /dev/stdout and /proc/self/fd/N, whose link texts
     * ("pipe:[123]") are no paths. */
    o->exists = 1;
    for (int fd = STDOUT_FILENO; fd <= STDERR_FILENO; fd++) {
      struct stat fs;
      if (S_ISREG(o->st.st_mode) && fstat(fd, &fs) == 0 && fs.st_dev == o->st.st_dev &&
          fs.st_ino == o->st.st_ino) {
        /* the file the shell opened for us (perhaps for appending): write it there */
        o->kind = OUT_FD;
        o->fd = fd;
        return 0;
      }
    }
    o->target = S_ISREG(o->st.st_mode) ? realpath(path, NULL) : strdup(path);
    if (!o->target) err = errno;
  } else {
    o->target = follow_links(path, &o->st, &o->exists, &err);
  }
  if (!o->target) {
    output_fail(o, "cannot create output file", err);
    return -1;
  }
  mode_t m = o->st.st_mode;
  if (!o->exists || S_ISREG(m)) {
    o->kind = OUT_REPLACE;
    if (o->exists && access(o->target, W_OK) != 0) { /* as `>` would refuse it */
      output_fail(o, NULL, errno);
      return -1;
    }
    /* The one sure test that the directory takes the temporary file is to make one. */
    char *tmp;
    int fd = make_temp(o, &tmp);
    if (fd < 0) {
      report_temp_failure(o, errno);
      return -1;
    }
    close(fd);
    unlink(tmp);
    free(tmp);
    return 0;
  }
  if (S_ISDIR(m)) {
    output_fail(o, NULL, EISDIR);
    return -1;
  }
  if (S_ISSOCK(m)) {
    fprintf(stderr, "%s: %s: is a socket: cannot write the report to it\n", prog, path);
    return -1;
  }
  o->kind = OUT_DIRECT; /* pipe, character or block device */
  if (access(o->target, W_OK) != 0) {
    output_fail(o, NULL, errno);
    return -1;
  }
  return 0;
}

int write_all(int fd, const char *buf, size_t len) {
  while (len > 0) {
    ssize_t w = write(fd, buf, len);
    if (w < 0) {
      if (errno == EINTR) continue;
      return -1;
    }
    buf += w, len -= (size_t)w;
  }
  return 0;
}

/* A pipe or device: opened as `>` would, written, closed. */
static int output_write_direct(const output *o, const char *buf, size_t len) {
  /* A reader that went away is a write error with a message, not a silent death. */
  signal(SIGPIPE, SIG_IGN);
  int fd = open(o->target, O_WRONLY | O_TRUNC | O_NOCTTY);
  if (fd < 0) {
    output_fail(o, NULL, errno);
    return -1;
  }
  if (write_all(fd, buf, len) != 0) {
    output_fail(o, "write error", errno);
    close(fd);
    return -1;
  }
  if (close(fd) != 0) {
    output_fail(o, "write error", errno);
    return -1;
  }
  return 0;
}

/* A regular file or a new path: a complete temporary file renamed over it. */
static int output_replace(const output *o, const char *buf, size_t len) {
  char *tmp;
  int fd = make_temp(o, &tmp);
  if (fd < 0) {
    report_temp_failure(o, errno);
    return -1;
  }
  /* mkstemp makes 0600; the file should look as if `>` had made it, or keep
   * the replaced file's owner and mode (chown first: it clears set-id bits). */
  mode_t mode;
  if (o->exists) {
    if (fchown(fd, o->st.st_uid, o->st.st_gid) != 0 && fchown(fd, (uid_t)-1, o->st.st_gid) != 0) {
      /* not ours to give away: the new file stays the writer's */
    }
    mode = o->st.st_mode & 07777;
  } else {
    mode_t mask = umask(0);
    umask(mask);
    mode = 0666 & ~mask;
  }
  int err = 0;
  if (fchmod(fd, mode) != 0) err = errno;
  if (!err && write_all(fd, buf, len) != 0) err = errno;
  if (!err && fsync(fd) != 0) err = errno;
  if (close(fd) != 0 && !err) err = errno;
  if (err) {
    output_fail(o, "write error", err);
    unlink(tmp);
    free(tmp);
    return -1;
  }
  if (rename(tmp, o->target) != 0) {
    output_fail(o, "cannot write output file", errno);
    unlink(tmp);
    free(tmp);
    return -1;
  }
  free(tmp);
  return 0;
}

int output_write(const output *o, const char *buf, size_t len) {
  if (o->kind == OUT_STDOUT) {
    if (fwrite(buf, 1, len, stdout) != len || fflush(stdout) != 0 || ferror(stdout)) {
      fprintf(stderr, "%s: write error on standard output: %s\n", prog, strerror(errno));
      return -1;
    }
    return 0;
  }
  if (o->kind == OUT_FD) {
    signal(SIGPIPE, SIG_IGN);
    if (write_all(o->fd, buf, len) != 0) {
      output_fail(o, "write error", errno);
      return -1;
    }
    return 0;
  }
  return o->kind == OUT_DIRECT ? output_write_direct(o, buf, len) : output_replace(o, buf, len);
}

/* A pipe's reader gets end-of-file rather than waiting for a writer that never comes
 * (as it would after `cmd > fifo`).  A reader started just before us may not have opened
 * its end yet (the open then fails with ENXIO): it is given a second to do so, which a
 * fast failure would otherwise beat (seen under load in make distcheck). */
void output_abandon(output *o) {
  if (o->kind == OUT_DIRECT && S_ISFIFO(o->st.st_mode)) {
    for (int tries = 0; tries < 100; tries++) {
      int fd = open(o->target, O_WRONLY | O_NONBLOCK | O_NOCTTY);
      if (fd >= 0) {
        close(fd);
        break;
      }
      if (errno != ENXIO) break;
      nanosleep(&(struct timespec){.tv_nsec = 10000000}, NULL); /* 10 ms */
    }
  }
  free(o->target);
  o->target = NULL;
}

void output_release(output *o) {
  free(o->target);
  o->target = NULL;
}

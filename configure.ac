dnl configure.ac — autoconf input for impcontact
AC_PREREQ([2.69])
AC_INIT([impcontact], [0.1.0], [impcontact-maintainers@users.noreply.example], [impcontact])
AC_CONFIG_SRCDIR([include/impcontact.h])
AC_CONFIG_AUX_DIR([build-aux])
AC_CONFIG_MACRO_DIR([m4])
AC_REQUIRE_AUX_FILE([tap-driver.sh])
AC_CONFIG_HEADERS([config.h])
AM_INIT_AUTOMAKE([1.15 foreign subdir-objects -Wall -Werror parallel-tests color-tests])
AM_SILENT_RULES([yes])
AC_PROG_CC
AC_USE_SYSTEM_EXTENSIONS
AM_PROG_AR
LT_INIT
PKG_PROG_PKG_CONFIG

dnl libtool interface version current:revision:age (not the package version)
AC_SUBST([IC_LT_VERSION], [0:0:0])

AC_SEARCH_LIBS([cos], [m])

dnl ---- GSL (pkg-config)
PKG_CHECK_MODULES([GSL], [gsl >= 2.5], [],
  [AC_MSG_ERROR([GSL not found: install the Debian package libgsl-dev (apt-get install libgsl-dev)])])

dnl ---- SUNDIALS: no pkg-config file on Debian; check headers and libraries.
AC_CHECK_HEADER([kinsol/kinsol.h], [],
  [AC_MSG_ERROR([SUNDIALS KINSOL headers not found: install the Debian package libsundials-dev])])
AC_CHECK_HEADER([nvector/nvector_serial.h], [],
  [AC_MSG_ERROR([SUNDIALS serial N_Vector header not found: install the Debian package libsundials-dev])])
AC_CHECK_HEADER([sunlinsol/sunlinsol_spgmr.h], [],
  [AC_MSG_ERROR([SUNDIALS SPGMR header not found: install the Debian package libsundials-dev])])
ic_save_LIBS=$LIBS
AC_CHECK_LIB([sundials_nvecserial], [N_VNew_Serial], [],
  [AC_MSG_ERROR([libsundials_nvecserial not found: install the Debian package libsundials-dev])])
AC_CHECK_LIB([sundials_sunlinsolspgmr], [SUNLinSol_SPGMR], [],
  [AC_MSG_ERROR([libsundials_sunlinsolspgmr not found: install the Debian package libsundials-dev])])
AC_CHECK_LIB([sundials_kinsol], [KINCreate], [],
  [AC_MSG_ERROR([libsundials_kinsol not found: install the Debian package libsundials-dev])])
SUNDIALS_LIBS="-lsundials_kinsol -lsundials_sunlinsolspgmr -lsundials_nvecserial"
LIBS=$ic_save_LIBS
AC_MSG_CHECKING([SUNDIALS major version])
AC_COMPUTE_INT([ic_sundials_major], [SUNDIALS_VERSION_MAJOR], [#include <sundials/sundials_config.h>],
  [AC_MSG_ERROR([cannot read SUNDIALS_VERSION_MAJOR: install the Debian package libsundials-dev])])
AC_MSG_RESULT([$ic_sundials_major])
AS_IF([test "$ic_sundials_major" -lt 6],
  [AC_MSG_ERROR([SUNDIALS >= 6 is required (found $ic_sundials_major): install libsundials-dev from Debian 12 or later])])
AC_SUBST([SUNDIALS_LIBS])

dnl ---- SuiteSparse UMFPACK: headers live under suitesparse/ on Debian.
AC_CHECK_HEADER([suitesparse/umfpack.h], [],
  [AC_MSG_ERROR([UMFPACK header suitesparse/umfpack.h not found: install the Debian package libsuitesparse-dev])])
ic_save_LIBS=$LIBS
AC_CHECK_LIB([umfpack], [umfpack_di_symbolic], [],
  [AC_MSG_ERROR([libumfpack not found: install the Debian package libsuitesparse-dev])])
LIBS=$ic_save_LIBS
UMFPACK_LIBS="-lumfpack"
AC_SUBST([UMFPACK_LIBS])

dnl ---- optional tools
AC_PATH_PROG([GNUPLOT], [gnuplot], [no])
AM_CONDITIONAL([HAVE_GNUPLOT], [test "x$GNUPLOT" != xno])
AC_PATH_PROG([MANDOC], [mandoc], [no])
AM_CONDITIONAL([HAVE_MANDOC], [test "x$MANDOC" != xno])
AC_PATH_PROG([VALGRIND], [valgrind], [no])

dnl ---- sanitizers
AC_ARG_ENABLE([sanitizers],
  [AS_HELP_STRING([--enable-sanitizers], [build with AddressSanitizer and UndefinedBehaviorSanitizer])],
  [], [enable_sanitizers=no])
AS_IF([test "x$enable_sanitizers" = xyes],
  [SAN_CFLAGS="-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined"
   SAN_LDFLAGS="-fsanitize=address,undefined"])
AC_SUBST([SAN_CFLAGS])
AC_SUBST([SAN_LDFLAGS])

WARN_CFLAGS="-Wall -Wextra -Wpedantic -Wshadow -Wstrict-prototypes -Wmissing-prototypes"
AC_SUBST([WARN_CFLAGS])

# Bash completion: where bash-completion.pc says (made relative to our prefix, so that
# `make distcheck` and non-/usr prefixes install inside the prefix), else Debian's place.
AC_ARG_WITH([bash-completion-dir],
  [AS_HELP_STRING([--with-bash-completion-dir=DIR],
    [install the bash completion into DIR (default: completionsdir of bash-completion.pc,
     else DATADIR/bash-completion/completions)])],
  [], [with_bash_completion_dir=yes])
AS_IF([test "x$with_bash_completion_dir" = xyes],
  [bashcompletiondir=`$PKG_CONFIG --define-variable=prefix='${prefix}' --define-variable=datadir='${datadir}' --variable=completionsdir bash-completion 2>/dev/null`
   AS_IF([test -z "$bashcompletiondir"], [bashcompletiondir='${datadir}/bash-completion/completions'])],
  [bashcompletiondir=$with_bash_completion_dir])
AC_SUBST([bashcompletiondir])

AC_CONFIG_FILES([Makefile impcontact.pc])
AC_OUTPUT

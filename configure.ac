dnl configure.ac — autoconf input for impcontact
AC_PREREQ([2.69])
dnl The version comes from IC_VERSION_* in include/impcontact.h, the one place it is set.
AC_INIT([impcontact],
  m4_esyscmd_s([awk '/^#define IC_VERSION_(MAJOR|MINOR|PATCH) /{v = v s $3; s = "."} END{printf "%s", v}' include/impcontact.h]),
  [impcontact-maintainers@users.noreply.example], [impcontact])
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
AC_PROG_LN_S
PKG_PROG_PKG_CONFIG

dnl libtool interface version current:revision:age (not the package version); the rule is
dnl in NEWS ("Library versioning").  0.2.0 added ic_result_method: current and age up one.
AC_SUBST([IC_LT_VERSION], [1:0:1])

AC_SEARCH_LIBS([cos], [m])

dnl Only the functions marked IC_API in include/impcontact.h leave the shared library.
IC_VISIBILITY_CFLAGS=
AC_MSG_CHECKING([whether $CC accepts -fvisibility=hidden])
ic_save_CFLAGS=$CFLAGS
CFLAGS="$CFLAGS -fvisibility=hidden -Werror"
AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[__attribute__((visibility("default"))) int f(void);]], [[]])],
  [IC_VISIBILITY_CFLAGS=-fvisibility=hidden; AC_MSG_RESULT([yes])], [AC_MSG_RESULT([no])])
CFLAGS=$ic_save_CFLAGS
AC_SUBST([IC_VISIBILITY_CFLAGS])

dnl Where the messages send people: the package names are the same on Debian 12 and 13.
m4_define([IC_DEB_SUNDIALS], [install libsundials-dev (Debian 12 and 13: apt-get install libsundials-dev)])
m4_define([IC_DEB_SUITESPARSE], [install libsuitesparse-dev (Debian 12 and 13: apt-get install libsuitesparse-dev)])
m4_define([IC_DEB_MPI], [install the MPI development files (Debian 12 and 13: apt-get install mpi-default-dev, which brings libopenmpi-dev), or pass MPI_CFLAGS and MPI_LIBS to configure])

dnl ---- GSL (pkg-config)
PKG_CHECK_MODULES([GSL], [gsl >= 2.5], [],
  [AC_MSG_ERROR([GSL >= 2.5 not found by pkg-config ($GSL_PKG_ERRORS): install libgsl-dev (Debian 12 and 13: apt-get install libgsl-dev)])])
ic_gsl_version=`$PKG_CONFIG --modversion gsl`

dnl ---- FFTW 3 (pkg-config): the explicit solver's convolutions (src/explicit/)
PKG_CHECK_MODULES([FFTW], [fftw3 >= 3.3], [],
  [AC_MSG_ERROR([FFTW >= 3.3 not found by pkg-config ($FFTW_PKG_ERRORS): install libfftw3-dev (Debian 12 and 13: apt-get install libfftw3-dev)])])
ic_fftw_version=`$PKG_CONFIG --modversion fftw3`
dnl FFTW's threads (libfftw3_threads, in Debian's libfftw3-dev): the explicit solver's
dnl transforms on more than one core when asked (ic_explicit_options.jobs); without it, one
ic_save_LIBS=$LIBS
AC_CHECK_LIB([fftw3_threads], [fftw_init_threads],
  [FFTW_LIBS="-lfftw3_threads $FFTW_LIBS"; ic_fftw_threads=yes
   AC_DEFINE([HAVE_FFTW3_THREADS], [1], [Define to 1 if libfftw3_threads is linked])],
  [ic_fftw_threads=no], [$FFTW_LIBS -lpthread])
LIBS=$ic_save_LIBS

dnl ---- SUNDIALS: no pkg-config file (Debian 12: 6.4, Debian 13: 7.1).  The version and
dnl whether it was built with MPI come from sundials/sundials_config.h.
AC_ARG_VAR([SUNDIALS_CFLAGS], [C preprocessor flags for SUNDIALS (e.g. -I/opt/sundials/include)])
AC_ARG_VAR([MPI_CFLAGS], [C preprocessor flags for MPI when SUNDIALS is built with MPI (found by pkg-config or mpicc if unset)])
AC_ARG_VAR([MPI_LIBS], [linker flags for MPI when SUNDIALS is built with MPI])
AC_ARG_VAR([MPICC], [MPI compiler wrapper asked for MPI flags when pkg-config has no MPI module])
ic_save_CPPFLAGS=$CPPFLAGS
CPPFLAGS="$CPPFLAGS $SUNDIALS_CFLAGS"
AC_CHECK_HEADER([sundials/sundials_config.h], [],
  [AC_MSG_ERROR([SUNDIALS header sundials/sundials_config.h not found: IC_DEB_SUNDIALS])])
AC_MSG_CHECKING([SUNDIALS version])
AC_COMPUTE_INT([ic_sundials_major], [SUNDIALS_VERSION_MAJOR], [#include <sundials/sundials_config.h>],
  [AC_MSG_ERROR([cannot read SUNDIALS_VERSION_MAJOR from sundials/sundials_config.h: IC_DEB_SUNDIALS])])
AC_COMPUTE_INT([ic_sundials_minor], [SUNDIALS_VERSION_MINOR], [#include <sundials/sundials_config.h>],
  [ic_sundials_minor=0])
ic_sundials_version=$ic_sundials_major.$ic_sundials_minor
AC_MSG_RESULT([$ic_sundials_version])
AS_IF([test "$ic_sundials_major" -lt 6 || { test "$ic_sundials_major" = 6 && test "$ic_sundials_minor" -lt 4; }],
  [AC_MSG_ERROR([SUNDIALS >= 6.4 is required (found $ic_sundials_version): IC_DEB_SUNDIALS])])
AC_MSG_CHECKING([whether SUNDIALS is built with MPI])
AC_COMPUTE_INT([ic_sundials_mpi], [SUNDIALS_MPI_ENABLED], [#include <sundials/sundials_config.h>],
  [ic_sundials_mpi=0])
AS_IF([test "$ic_sundials_mpi" = 1], [ic_sundials_mpi=yes], [ic_sundials_mpi=no])
AC_MSG_RESULT([$ic_sundials_mpi])

dnl With MPI, SUNDIALS 7's sundials_types.h includes <mpi.h> (SUNComm is MPI_Comm) and
dnl SUN_COMM_NULL names an MPI object, so the library then compiles and links with MPI.
dnl SUNDIALS 6 headers do not need it; its static libraries may, hence Libs.private.
ic_mpi_source=none
ic_mpi_needed=no
AS_IF([test "$ic_sundials_mpi" = yes], [
  AC_MSG_CHECKING([for MPI C flags])
  AS_IF([test -n "$MPI_CFLAGS$MPI_LIBS"], [ic_mpi_source="MPI_CFLAGS/MPI_LIBS"], [
    for ic_m in mpi-c ompi-c mpich; do
      AS_IF([test -n "$PKG_CONFIG" && $PKG_CONFIG --exists $ic_m 2>/dev/null], [
        MPI_CFLAGS=`$PKG_CONFIG --cflags $ic_m`
        MPI_LIBS=`$PKG_CONFIG --libs $ic_m`
        ic_mpi_source="pkg-config $ic_m"
        break])
    done
    AS_IF([test "$ic_mpi_source" = none], [
      AS_IF([test -z "$MPICC"], [AC_PATH_PROGS([MPICC], [mpicc], [])])
      AS_IF([test -n "$MPICC" && ic_c=`$MPICC -showme:compile 2>/dev/null` &&
             ic_l=`$MPICC -showme:link 2>/dev/null`], [
        MPI_CFLAGS=$ic_c; MPI_LIBS=$ic_l; ic_mpi_source="$MPICC -showme"],
        [AS_IF([test -n "$MPICC" && ic_s=`$MPICC -show 2>/dev/null`], [
          dnl MPICH: the whole compiler command line; keep -I/-D for CFLAGS, -L/-l/-Wl for LIBS.
          MPI_CFLAGS=; MPI_LIBS=
          for ic_w in $ic_s; do
            case $ic_w in
              -I*|-D*) MPI_CFLAGS="$MPI_CFLAGS $ic_w" ;;
              -L*|-l*|-Wl,*) MPI_LIBS="$MPI_LIBS $ic_w" ;;
            esac
          done
          ic_mpi_source="$MPICC -show"])])])])
  AC_MSG_RESULT([$ic_mpi_source])
  AC_MSG_CHECKING([whether the SUNDIALS headers need the MPI flags])
  AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[#include <sundials/sundials_types.h>]], [[]])],
    [AC_MSG_RESULT([no])],
    [CPPFLAGS="$CPPFLAGS $MPI_CFLAGS"
     AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[#include <sundials/sundials_types.h>]], [[]])],
       [AC_MSG_RESULT([yes]); ic_mpi_needed=yes],
       [AS_IF([test "$ic_mpi_source" = none],
          [AC_MSG_ERROR([SUNDIALS $ic_sundials_version is built with MPI and its sundials/sundials_types.h needs <mpi.h>, but no MPI flags were found (no pkg-config module mpi-c, ompi-c or mpich; no mpicc): IC_DEB_MPI])],
          [AC_MSG_ERROR([SUNDIALS $ic_sundials_version is built with MPI; sundials/sundials_types.h does not compile with the MPI flags from $ic_mpi_source ($MPI_CFLAGS): see config.log; IC_DEB_MPI])])])])
])

AC_CHECK_HEADER([kinsol/kinsol.h], [],
  [AC_MSG_ERROR([SUNDIALS KINSOL header kinsol/kinsol.h not found or not compilable (see config.log): IC_DEB_SUNDIALS])])
AC_CHECK_HEADER([nvector/nvector_serial.h], [],
  [AC_MSG_ERROR([SUNDIALS serial N_Vector header nvector/nvector_serial.h not found: IC_DEB_SUNDIALS])])
AC_CHECK_HEADER([sunlinsol/sunlinsol_spgmr.h], [],
  [AC_MSG_ERROR([SUNDIALS SPGMR header sunlinsol/sunlinsol_spgmr.h not found: IC_DEB_SUNDIALS])])

dnl The libraries.  sundials_core (SUNDIALS 7) carries the context and error handling that
dnl SUNDIALS 6 compiled into every package library; link it where it exists.
AS_IF([test "$ic_mpi_needed" = yes], [ic_mpi_link=$MPI_LIBS], [ic_mpi_link=])
ic_save_LIBS=$LIBS
LIBS="$ic_mpi_link $LIBS"
ic_sundials_core=
AC_CHECK_LIB([sundials_core], [SUNContext_Create], [ic_sundials_core=-lsundials_core],
  [AS_IF([test "$ic_sundials_major" -ge 7],
    [AC_MSG_ERROR([libsundials_core not found (SUNDIALS $ic_sundials_version needs it): IC_DEB_SUNDIALS])])])
AC_CHECK_LIB([sundials_nvecserial], [N_VNew_Serial], [:],
  [AC_MSG_ERROR([library libsundials_nvecserial not found: IC_DEB_SUNDIALS])], [$ic_sundials_core])
AC_CHECK_LIB([sundials_sunlinsolspgmr], [SUNLinSol_SPGMR], [:],
  [AC_MSG_ERROR([library libsundials_sunlinsolspgmr not found: IC_DEB_SUNDIALS])], [$ic_sundials_core])
AC_CHECK_LIB([sundials_kinsol], [KINCreate], [:],
  [AC_MSG_ERROR([library libsundials_kinsol not found: IC_DEB_SUNDIALS])], [$ic_sundials_core])
LIBS=$ic_save_LIBS
SUNDIALS_LIBS="-lsundials_kinsol -lsundials_sunlinsolspgmr -lsundials_nvecserial $ic_sundials_core"
AS_IF([test "$ic_mpi_needed" = yes], [
  SUNDIALS_CFLAGS="$SUNDIALS_CFLAGS $MPI_CFLAGS"
  SUNDIALS_LIBS="$SUNDIALS_LIBS $MPI_LIBS"])
dnl For a static link: what the static SUNDIALS libraries may need besides (MPI with MPI).
SUNDIALS_LIBS_PRIVATE=
AS_IF([test "$ic_sundials_mpi" = yes && test "$ic_mpi_needed" = no], [SUNDIALS_LIBS_PRIVATE=$MPI_LIBS])

dnl ---- How KINSOL is linked.  A SUNDIALS 7 built with MPI (Debian 13's) makes every process
dnl that loads libsundials_core.so load Open MPI: 43 libraries, about 170 ms before main, and
dnl UCX's constructor rewriting the process's mmap.  A serial KINSOL solve never calls MPI,
dnl so by default the library then takes KINSOL from the same package's static archives into
dnl one private object, with src/nonlinear/mpi_null.c answering the MPI names (never reached) and every
dnl SUNDIALS and MPI name made local: no MPI at run time, nothing exported.
AC_ARG_WITH([sundials-link],
  [AS_HELP_STRING([--with-sundials-link=auto|static|shared],
    [static: a private copy of KINSOL from the static SUNDIALS archives (libsundials_*.a), so
     that an MPI-built SUNDIALS does not load MPI; shared: link libsundials_*.so; auto
     (default): static when the SUNDIALS headers need MPI (SUNDIALS 7 built with MPI) and the
     archives link without it, else shared])],
  [], [with_sundials_link=auto])
AC_ARG_VAR([SUNDIALS_LIBDIR], [directory of the static SUNDIALS archives (default: the compiler's library path)])
AS_CASE([$with_sundials_link], [auto|static|shared], [],
  [AC_MSG_ERROR([--with-sundials-link=$with_sundials_link: use auto, static or shared])])
ic_sundials_link=shared
ic_sundials_link_why="SUNDIALS does not load MPI"
AS_IF([test "$with_sundials_link" = shared], [ic_sundials_link_why="--with-sundials-link=shared"])
AS_IF([test "$with_sundials_link" = static || { test "$with_sundials_link" = auto && test "$ic_mpi_needed" = yes; }], [
  AC_MSG_CHECKING([for the static SUNDIALS archives])
  SUNDIALS_ARCHIVES=
  ic_missing=
  for ic_a in sundials_kinsol sundials_sunlinsolspgmr sundials_nvecserial sundials_core; do
    AS_IF([test -n "$SUNDIALS_LIBDIR"], [ic_f=$SUNDIALS_LIBDIR/lib$ic_a.a], [ic_f=`$CC $CFLAGS -print-file-name=lib$ic_a.a`])
    AS_IF([test -f "$ic_f"], [SUNDIALS_ARCHIVES="$SUNDIALS_ARCHIVES $ic_f"], [ic_missing="$ic_missing lib$ic_a.a"])
  done
  AS_IF([test -z "$ic_missing"], [AC_MSG_RESULT([yes])], [AC_MSG_RESULT([no:$ic_missing])])
  AC_CHECK_TOOL([OBJCOPY], [objcopy], [no])
  AS_IF([test -n "$ic_missing"], [ic_why="no static archives ($ic_missing)"],
    [test "$ic_sundials_major" -lt 7], [ic_why="SUNDIALS $ic_sundials_version has no libsundials_core"],
    [test "x$OBJCOPY" = xno], [ic_why="no objcopy"],
    [ic_why=])
  AS_IF([test -z "$ic_why"], [
    dnl The archives must link into a program with src/nonlinear/mpi_null.c and no MPI library.
    AC_MSG_CHECKING([whether KINSOL links from the archives without MPI])
    ic_save_LIBS=$LIBS
    ic_save_CPPFLAGS2=$CPPFLAGS
    CPPFLAGS="$CPPFLAGS $SUNDIALS_CFLAGS"
    LIBS="$srcdir/src/nonlinear/mpi_null.c $SUNDIALS_ARCHIVES -lm $LIBS"
    AC_LINK_IFELSE([AC_LANG_PROGRAM([[#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_spgmr.h>]],
      [[SUNContext ctx; if (SUNContext_Create(SUN_COMM_NULL, &ctx)) return 1;
        N_Vector v = N_VNew_Serial(2, ctx); SUNLinearSolver ls = SUNLinSol_SPGMR(v, SUN_PREC_RIGHT, 3, ctx);
        void *k = KINCreate(ctx); KINFree(&k); SUNLinSolFree(ls); N_VDestroy(v); SUNContext_Free(&ctx);]])],
      [AC_MSG_RESULT([yes])], [AC_MSG_RESULT([no]); ic_why="the archives do not link without MPI (see config.log)"])
    LIBS=$ic_save_LIBS
    CPPFLAGS=$ic_save_CPPFLAGS2])
  AS_IF([test -z "$ic_why"], [
    ic_sundials_link=static
    AS_IF([test "$with_sundials_link" = static], [ic_sundials_link_why="--with-sundials-link=static"],
      [ic_sundials_link_why="SUNDIALS $ic_sundials_version is built with MPI; its shared libraries would load it"])
    dnl Nothing of SUNDIALS or MPI to link against: the private object carries it.
    SUNDIALS_LIBS=
    SUNDIALS_LIBS_PRIVATE=],
    [AS_IF([test "$with_sundials_link" = static], [AC_MSG_ERROR([--with-sundials-link=static: $ic_why])])
     ic_sundials_link_why="$ic_why"
     AC_MSG_WARN([KINSOL linked from the shared SUNDIALS libraries, which load MPI: $ic_why])])
])
AC_SUBST([SUNDIALS_ARCHIVES])
AC_SUBST([IC_SUNDIALS_LINK], [$ic_sundials_link])
AM_CONDITIONAL([PRIVATE_SUNDIALS], [test "$ic_sundials_link" = static])
CPPFLAGS=$ic_save_CPPFLAGS
AC_SUBST([SUNDIALS_LIBS])
AC_SUBST([SUNDIALS_LIBS_PRIVATE])
AC_SUBST([SUNDIALS_CFLAGS])

dnl ---- SuiteSparse UMFPACK: SuiteSparse 7 ships UMFPACK.pc (Debian 13: 7.10); 5.x has no
dnl pkg-config file (Debian 12: 5.12), so probe the header and the library there.  Debian puts
dnl the headers under suitesparse/ in both.
ic_umfpack_source=
PKG_CHECK_MODULES([UMFPACK], [UMFPACK], [ic_umfpack_source="pkg-config UMFPACK"], [:])
ic_save_CPPFLAGS=$CPPFLAGS
CPPFLAGS="$CPPFLAGS $UMFPACK_CFLAGS"
AC_CHECK_HEADERS([suitesparse/umfpack.h], [],
  [AC_CHECK_HEADERS([umfpack.h], [],
    [AC_MSG_ERROR([UMFPACK header (suitesparse/umfpack.h or umfpack.h) not found: IC_DEB_SUITESPARSE])])])
CPPFLAGS=$ic_save_CPPFLAGS
AS_IF([test -z "$ic_umfpack_source"], [
  ic_umfpack_source="header and library probe"
  ic_save_LIBS=$LIBS
  AC_CHECK_LIB([umfpack], [umfpack_di_symbolic], [:],
    [AC_MSG_ERROR([library libumfpack not found: IC_DEB_SUITESPARSE])])
  LIBS=$ic_save_LIBS
  UMFPACK_LIBS="-lumfpack"
  dnl What libumfpack.a needs in a static link (SuiteSparse 5: AMD, CHOLMOD for the
  dnl orderings, their helpers, BLAS); only the ones present.
  UMFPACK_LIBS_PRIVATE=
  for ic_l in cholmod amd camd colamd ccolamd suitesparseconfig lapack blas; do
    AC_CHECK_LIB([$ic_l], [main], [UMFPACK_LIBS_PRIVATE="$UMFPACK_LIBS_PRIVATE -l$ic_l"])
  done
  UMFPACK_REQUIRES_PRIVATE=], [
  UMFPACK_LIBS_PRIVATE=
  UMFPACK_REQUIRES_PRIVATE=UMFPACK])
dnl impcontact.pc: UMFPACK by its own module where it has one, by -l flags elsewhere.
AS_IF([test -n "$UMFPACK_REQUIRES_PRIVATE"], [UMFPACK_PC_LIBS=],
  [UMFPACK_PC_LIBS="$UMFPACK_LIBS$UMFPACK_LIBS_PRIVATE"])
AC_SUBST([UMFPACK_PC_LIBS])
AC_SUBST([UMFPACK_REQUIRES_PRIVATE])
ic_umfpack_version=`$PKG_CONFIG --modversion UMFPACK 2>/dev/null`
AS_IF([test -z "$ic_umfpack_version"], [
  AC_COMPUTE_INT([ic_ss_major], [SUITESPARSE_MAIN_VERSION],
    [#ifdef HAVE_SUITESPARSE_UMFPACK_H
#include <suitesparse/umfpack.h>
#else
#include <umfpack.h>
#endif], [ic_ss_major=unknown])
  ic_umfpack_version="SuiteSparse $ic_ss_major"], [ic_umfpack_version="UMFPACK $ic_umfpack_version"])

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
dnl CI builds with --enable-werror on Debian 12 (GCC 12) and 13 (GCC 14): a new compiler's
dnl warning fails there, not in a user's build.
AC_ARG_ENABLE([werror],
  [AS_HELP_STRING([--enable-werror], [treat compiler warnings as errors (what CI builds with)])],
  [], [enable_werror=no])
AS_IF([test "x$enable_werror" = xyes], [WARN_CFLAGS="$WARN_CFLAGS -Werror"])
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

dnl ---- the Python package (python/): a C extension over the public API, built where an
dnl interpreter with its headers and NumPy is found.  auto (default) leaves it out silently
dnl without them, yes fails.  The interpreter: PYTHON, else the first of python3 on PATH and
dnl /usr/bin/python3 that has both (a python3 of pyenv or a venv first on PATH may lack NumPy
dnl while the system's has it).
AC_ARG_ENABLE([python],
  [AS_HELP_STRING([--enable-python=auto|yes|no],
    [build and install the Python 3 package impcontact (needs Python's headers and NumPy; default: auto)])],
  [], [enable_python=auto])
AS_CASE([$enable_python], [auto|yes|no], [], [AC_MSG_ERROR([--enable-python=$enable_python: use auto, yes or no])])
AC_ARG_WITH([python-dir],
  [AS_HELP_STRING([--with-python-dir=DIR],
    [install the Python package into DIR/impcontact (default: the interpreter's directory for the prefix:
     PREFIX/lib/python3/dist-packages for /usr on Debian, PREFIX/lib/python3.X/dist-packages for
     /usr/local there, else PREFIX/lib/python3.X/site-packages)])],
  [], [with_python_dir=])
AC_ARG_VAR([PYTHON], [the Python 3 interpreter of the Python package])
ic_python=no
ic_python_why="--enable-python=no"
PYTHON_CFLAGS=
PYTHON_EXT_SUFFIX=
PYTHON_DIR=
AS_IF([test "$enable_python" != no], [
  AS_IF([test -n "$PYTHON"], [ic_py_candidates=$PYTHON], [ic_py_candidates="python3 /usr/bin/python3"])
  ic_python_why="no Python 3 interpreter ($ic_py_candidates)"
  ic_py_tried=
  for ic_py in $ic_py_candidates; do
    ic_py_path=`command -v "$ic_py" 2>/dev/null`
    test -n "$ic_py_path" || continue
    case " $ic_py_tried " in *" $ic_py_path "*) continue;; esac
    ic_py_tried="$ic_py_tried $ic_py_path"
    AC_MSG_CHECKING([for Python's headers and NumPy with $ic_py_path])
    ic_py_inc=`"$ic_py_path" -c 'import sys, sysconfig; assert sys.version_info >= (3, 9); print(sysconfig.get_paths()[["include"]])' 2>/dev/null`
    AS_IF([test -z "$ic_py_inc"], [AC_MSG_RESULT([no: not Python >= 3.9]); ic_python_why="$ic_py_path is not Python >= 3.9"; continue])
    AS_IF([! "$ic_py_path" -c 'import numpy' > /dev/null 2>&1],
      [AC_MSG_RESULT([no: no NumPy]); ic_python_why="$ic_py_path cannot import numpy (Debian: python3-numpy)"; continue])
    ic_save_CPPFLAGS3=$CPPFLAGS
    CPPFLAGS="$CPPFLAGS -I$ic_py_inc"
    AC_COMPILE_IFELSE([AC_LANG_PROGRAM([[#define PY_SSIZE_T_CLEAN
#include <Python.h>]], [[return Py_IsInitialized();]])], [ic_py_h=yes], [ic_py_h=no])
    CPPFLAGS=$ic_save_CPPFLAGS3
    AS_IF([test $ic_py_h = no],
      [AC_MSG_RESULT([no: no Python.h in $ic_py_inc]); ic_python_why="no Python.h for $ic_py_path (Debian: python3-dev)"; continue])
    AC_MSG_RESULT([yes])
    PYTHON=$ic_py_path
    PYTHON_CFLAGS="-I$ic_py_inc"
    PYTHON_EXT_SUFFIX=`"$PYTHON" -c 'import sysconfig; print(sysconfig.get_config_var("EXT_SUFFIX") or ".so")'`
    ic_python=yes
    break
  done
  AS_IF([test $ic_python = no && test "$enable_python" = yes], [AC_MSG_ERROR([--enable-python=yes: $ic_python_why])])
])
AS_IF([test $ic_python = yes], [
  AS_IF([test -n "$with_python_dir"], [PYTHON_DIR=$with_python_dir], [
    ic_py_prefix=$prefix
    test "x$ic_py_prefix" = xNONE && ic_py_prefix=$ac_default_prefix
    dnl the first of the prefix's candidate directories that the interpreter searches, given
    dnl relative to ${prefix} so that make install prefix=... and distcheck follow
    ic_py_rel=`"$PYTHON" -c '
import sys
p = sys.argv[[1]]
v = "python%d.%d" % sys.version_info[[:2]]
c = [[p + "/lib/python3/dist-packages", p + "/lib/" + v + "/dist-packages", p + "/lib/" + v + "/site-packages"]]
print(next((d for d in c if d in sys.path), c[[2]])[[len(p):]])' "$ic_py_prefix"`
    PYTHON_DIR="\${prefix}$ic_py_rel"])
  ic_python_sum="yes, $PYTHON (`"$PYTHON" -c 'import sys, numpy; print("Python %d.%d.%d, NumPy %s" % (sys.version_info[[:3]] + (numpy.__version__,)))'`), into $PYTHON_DIR/impcontact"
  ic_py_pytest=`"$PYTHON" -c 'import pytest; print(pytest.__version__)' 2>/dev/null`
  AS_IF([test -n "$ic_py_pytest"], [ic_python_sum="$ic_python_sum; pytest $ic_py_pytest"],
    [ic_python_sum="$ic_python_sum; no pytest: make check skips its tests"])
], [ic_python_sum="no ($ic_python_why)"])
AC_SUBST([PYTHON_CFLAGS])
AC_SUBST([PYTHON_EXT_SUFFIX])
AC_SUBST([PYTHON_DIR])
AM_CONDITIONAL([HAVE_PYTHON], [test $ic_python = yes])

AC_CONFIG_FILES([Makefile impcontact.pc])
AC_OUTPUT

dnl The summary is printed even with --quiet: it says which dependency versions and which MPI
dnl flags the build uses, the first thing to look at when a build differs between systems.
AS_IF([test -n "$IC_VISIBILITY_CFLAGS"], [ic_exports="the IC_API functions of impcontact.h ($IC_VISIBILITY_CFLAGS)"],
  [ic_exports="every ic_* function (the compiler has no -fvisibility=hidden)"])
AS_CASE([$ic_sundials_mpi/$ic_mpi_needed],
  [yes/yes], [ic_mpi_use="compiles and links the library (the SUNDIALS headers include <mpi.h>)"],
  [yes/no], [ic_mpi_use="only in impcontact.pc's Libs.private (the SUNDIALS headers do not need <mpi.h>)"],
  [ic_mpi_use="not used (SUNDIALS without MPI)"])
AS_IF([test "$ic_sundials_link" = static],
  [ic_mpi_use="compiles the library only: a private KINSOL from the static archives, no MPI at run time"
   ic_kinsol_link="private copy from the static archives ($ic_sundials_link_why)"],
  [ic_kinsol_link="shared libsundials ($ic_sundials_link_why)"])
cat <<_IC_EOF
impcontact $PACKAGE_VERSION (libtool $IC_LT_VERSION), prefix $prefix
  GSL       $ic_gsl_version (pkg-config gsl)
  FFTW      $ic_fftw_version (pkg-config fftw3), threads: $ic_fftw_threads
  SUNDIALS  $ic_sundials_version, sundials_core: ${ic_sundials_core:-no (SUNDIALS 6)}, built with MPI: $ic_sundials_mpi
  KINSOL    $ic_kinsol_link
  MPI       $ic_mpi_use
            flags from $ic_mpi_source: `echo $MPI_CFLAGS $MPI_LIBS`
  UMFPACK   $ic_umfpack_version ($ic_umfpack_source)
  exports   $ic_exports
  Python    $ic_python_sum
_IC_EOF

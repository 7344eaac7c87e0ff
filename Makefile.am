## Makefile.am — automake input for impcontact
ACLOCAL_AMFLAGS = -I m4

AM_CPPFLAGS = -I$(top_srcdir)/include -I$(top_srcdir)/src
AM_CFLAGS = -std=c11 $(WARN_CFLAGS) $(GSL_CFLAGS) $(FFTW_CFLAGS) $(SUNDIALS_CFLAGS) $(UMFPACK_CFLAGS) $(SAN_CFLAGS) \
	$(IC_VISIBILITY_CFLAGS)
AM_LDFLAGS = $(SAN_LDFLAGS)

include_HEADERS = include/impcontact.h
# The examples (scenes, the measured table, gnuplot scripts, the API example), so that a user
# of an installed copy can run them: $(docdir)/examples.
exampledir = $(docdir)/examples
example_DATA = $(EXAMPLE_FILES) examples/api-example.c
pkgconfigdir = $(libdir)/pkgconfig
pkgconfig_DATA = impcontact.pc

lib_LTLIBRARIES = libimpcontact.la
# one line per module (src/FOLDER/), from the bottom up (doc/architecture.md; tests/layering.sh)
libimpcontact_la_SOURCES = \
	src/util/util.c src/util/util.h \
	src/scene/scene.c src/scene/scene.h \
	src/micro/microgeometry.c src/micro/microgeometry.h \
	src/punch/punch.c src/punch/punch.h \
	src/basis/mapped_angle.c src/basis/mapped_angle.h src/basis/kernel_sweeps.c \
	src/basis/kernel_sweeps.h src/basis/mapped_tables.c src/basis/mapped_tables.h \
	src/basis/table_cache.c src/basis/table_cache.h \
	src/linalg/linsolve.c src/linalg/linsolve.h src/linalg/blas_threads.c \
	src/disc/discretisation.c src/disc/discretisation.h \
	src/plan/plan.c src/plan/plan.h \
	src/level/solver.c src/level/solver.h src/level/complete.c src/level/complete.h \
	src/result/result.c src/result/result.h src/result/kind.h \
	src/adapt/ladder.c src/adapt/ladder.h src/adapt/estimate.c src/adapt/estimate.h \
	src/adapt/climb.c src/adapt/climb.h \
	src/scheme/paper.c src/scheme/spectral.c src/scheme/winkler.c src/scheme/mapped.c src/scheme/panel.c \
	src/problem/centred.c src/problem/complete.c \
	src/pipeline/pipeline.c src/pipeline/checks.c \
	src/output/record.c src/output/record.h src/output/report.c \
	src/output/text.c src/output/json.c src/output/tsv.c \
	src/study/sweep.c src/study/convergence.c \
	src/explicit/explicit.c src/explicit/explicit.h src/explicit/explicit_object.h \
	src/explicit/cg.c src/explicit/fftconv.c src/explicit/fftconv.h \
	src/explicit/compare.c src/explicit/write.c \
	src/batch/batch.c src/batch/batch.h
libimpcontact_la_LIBADD = $(SUNDIALS_LIBS) $(UMFPACK_LIBS) $(GSL_LIBS) $(FFTW_LIBS) -lm -lpthread
# The ABI is the IC_API functions of impcontact.h (-fvisibility=hidden); the regex only keeps
# a compiler without visibility support from exporting non-ic_ names.
libimpcontact_la_LDFLAGS = -version-info $(IC_LT_VERSION) -export-symbols-regex '^ic_[a-z]' $(AM_LDFLAGS)

bin_PROGRAMS = src/impcontact
# Relink the library and the program when libdir changes (./configure --prefix=... after an
# earlier build): libtool decides at link time whether the installed program needs a run
# path to libdir, and `make install` reuses that decision.  The stamp changes only with libdir.
EXTRA_libimpcontact_la_DEPENDENCIES = ic-libdir.stamp
EXTRA_src_impcontact_DEPENDENCIES = ic-libdir.stamp
ic-libdir.stamp: Makefile
	@echo '$(libdir)' > $@.tmp; if cmp -s $@.tmp $@; then rm -f $@.tmp; else mv -f $@.tmp $@; fi
DISTCLEANFILES = ic-libdir.stamp
# After a real install (no DESTDIR) the installed program must start.  Into a directory of
# the dynamic loader's search path (/usr/local/lib) its cache needs `ldconfig` (run here
# when root); anywhere else the program carries a run path, or the message says what to do.
install-exec-hook:
	@if test -z '$(DESTDIR)' && ! '$(bindir)/impcontact$(EXEEXT)' --version > /dev/null 2>&1; then \
	  if test "`id -u 2>/dev/null`" = 0 && command -v ldconfig > /dev/null 2>&1; then \
	    echo "ldconfig  (so that $(bindir)/impcontact finds libimpcontact in $(libdir))"; ldconfig; fi; \
	  '$(bindir)/impcontact$(EXEEXT)' --version > /dev/null 2>&1 || { \
	    echo "*** $(bindir)/impcontact does not find libimpcontact.so.0 in $(libdir)."; \
	    echo "*** As root run ldconfig (for a directory listed in /etc/ld.so.conf.d), or run it with"; \
	    echo "*** LD_LIBRARY_PATH=$(libdir) in the environment."; }; \
	fi
# Built with every build so the documented example keeps compiling.
noinst_PROGRAMS = examples/api-example examples/batch-example
examples_api_example_SOURCES = examples/api-example.c
examples_api_example_LDADD = libimpcontact.la
examples_batch_example_SOURCES = examples/batch-example.c
examples_batch_example_LDADD = libimpcontact.la
src_impcontact_SOURCES = src/cli/impcontact.c src/cli/cli.h src/cli/output.c src/cli/output.h \
	src/cli/progress.c src/cli/progress.h src/cli/batch.c src/cli/batch.h
src_impcontact_LDADD = libimpcontact.la

# ---------------------------------------------------------------- tests
# Unit tests link the library's objects directly (internal headers);
# CLI tests drive the installed-style binary.
TEST_LIBS = libimpcontact.la $(SUNDIALS_LIBS) $(UMFPACK_LIBS) $(GSL_LIBS) $(FFTW_LIBS) -lm
# the longest first (test_honesty, test_complete, test_punch_orders, test_panel, test_punch_profiles): under
# make check -j2 a long test started last runs alone at the end
check_PROGRAMS = tests/test_honesty tests/test_complete tests/test_punch_orders tests/test_panel tests/test_punch_profiles \
	tests/test_schemes tests/test_microgeometry tests/test_winkler tests/test_full \
	tests/test_checks tests/test_stress \
	tests/test_threads tests/test_messages tests/test_batch tests/test_record \
	tests/test_punch tests/test_plan tests/test_roundtrip tests/test_mapped \
	tests/test_asymmetric tests/test_mapped_tables \
	tests/test_idle tests/test_continuation tests/test_explicit
tests_test_panel_SOURCES = tests/test_panel.c tests/tap.h tests/solve.h
tests_test_panel_LDFLAGS = -static
tests_test_panel_LDADD = $(TEST_LIBS)
tests_test_explicit_SOURCES = tests/test_explicit.c tests/tap.h
tests_test_explicit_LDFLAGS = -static
tests_test_explicit_LDADD = $(TEST_LIBS)
tests_test_mapped_SOURCES = tests/test_mapped.c tests/tap.h
tests_test_mapped_CFLAGS = $(AM_CFLAGS) -pthread
tests_test_mapped_LDFLAGS = -static -pthread
tests_test_mapped_LDADD = $(TEST_LIBS)
tests_test_mapped_tables_SOURCES = tests/test_mapped_tables.c tests/tap.h
tests_test_mapped_tables_LDFLAGS = -static
tests_test_mapped_tables_LDADD = $(TEST_LIBS)
tests_test_plan_SOURCES = tests/test_plan.c tests/tap.h
tests_test_plan_LDFLAGS = -static
tests_test_plan_LDADD = $(TEST_LIBS)
tests_test_microgeometry_SOURCES = tests/test_microgeometry.c
tests_test_microgeometry_LDFLAGS = -static
tests_test_microgeometry_LDADD = $(TEST_LIBS)
tests_test_winkler_SOURCES = tests/test_winkler.c
tests_test_winkler_LDFLAGS = -static
tests_test_winkler_LDADD = $(TEST_LIBS)
tests_test_schemes_SOURCES = tests/test_schemes.c tests/tap.h
tests_test_schemes_LDFLAGS = -static
tests_test_schemes_LDADD = $(TEST_LIBS)
tests_test_stress_SOURCES = tests/test_stress.c tests/tap.h
tests_test_stress_LDFLAGS = -static
tests_test_stress_LDADD = $(TEST_LIBS)
tests_test_asymmetric_SOURCES = tests/test_asymmetric.c tests/tap.h tests/solve.h
tests_test_asymmetric_LDFLAGS = -static
tests_test_asymmetric_LDADD = $(TEST_LIBS)
tests_test_punch_profiles_SOURCES = tests/test_punch_profiles.c tests/tap.h tests/solve.h
tests_test_punch_orders_SOURCES = tests/test_punch_orders.c tests/tap.h tests/solve.h
tests_test_punch_orders_LDFLAGS = -static
tests_test_punch_orders_LDADD = $(TEST_LIBS)
tests_test_complete_SOURCES = tests/test_complete.c tests/tap.h tests/solve.h
tests_test_complete_LDFLAGS = -static
tests_test_complete_LDADD = $(TEST_LIBS)
tests_test_punch_profiles_LDFLAGS = -static
tests_test_punch_profiles_LDADD = $(TEST_LIBS)
tests_test_punch_SOURCES = tests/test_punch.c tests/tap.h
tests_test_punch_LDFLAGS = -static
tests_test_punch_LDADD = $(TEST_LIBS)
tests_test_checks_SOURCES = tests/test_checks.c tests/tap.h
tests_test_checks_LDFLAGS = -static
tests_test_checks_LDADD = $(TEST_LIBS)
tests_test_continuation_SOURCES = tests/test_continuation.c tests/tap.h
tests_test_continuation_LDFLAGS = -static
tests_test_continuation_LDADD = $(TEST_LIBS)
tests_test_full_SOURCES = tests/test_full.c tests/tap.h tests/solve.h
tests_test_full_LDFLAGS = -static
tests_test_full_LDADD = $(TEST_LIBS)
tests_test_honesty_SOURCES = tests/test_honesty.c tests/tap.h
tests_test_honesty_LDFLAGS = -static
tests_test_honesty_LDADD = $(TEST_LIBS)
tests_test_threads_SOURCES = tests/test_threads.c tests/tap.h
tests_test_threads_CFLAGS = $(AM_CFLAGS) -pthread
tests_test_threads_LDFLAGS = -static -pthread
tests_test_threads_LDADD = $(TEST_LIBS)
tests_test_messages_SOURCES = tests/test_messages.c tests/tap.h
# linked against the shared library, as a user's program is (no -static)
tests_test_idle_SOURCES = tests/test_idle.c tests/tap.h tests/solve.h
tests_test_idle_LDADD = libimpcontact.la
tests_test_messages_LDADD = libimpcontact.la
tests_test_batch_SOURCES = tests/test_batch.c tests/tap.h
tests_test_batch_CFLAGS = $(AM_CFLAGS) -pthread
tests_test_batch_LDFLAGS = -static -pthread
tests_test_batch_LDADD = $(TEST_LIBS)
tests_test_record_SOURCES = tests/test_record.c tests/tap.h
tests_test_record_LDFLAGS = -static
tests_test_record_LDADD = $(TEST_LIBS)
tests_test_roundtrip_SOURCES = tests/test_roundtrip.c tests/tap.h
tests_test_roundtrip_LDADD = libimpcontact.la

# python.sh (about 20 s) and corpus.sh (about 15 s) first, for the same reason
TESTS = tests/python.sh tests/corpus.sh $(check_PROGRAMS) tests/bad-inputs.sh tests/docs-lists.sh \
	tests/cli.sh tests/man.sh tests/install.sh tests/sweep.sh \
	tests/fuzz-replay.sh tests/output.sh tests/premises.sh tests/terminal.sh \
	tests/ux.sh tests/completion.sh tests/docs-check.sh tests/install-docs.sh tests/batch.sh \
	tests/abi.sh tests/version.sh tests/layering.sh tests/tables.sh tests/elastic.sh \
	tests/explicit.sh
LOG_DRIVER = env AM_TAP_AWK='$(AWK)' $(SHELL) $(top_srcdir)/build-aux/tap-driver.sh
# The shell tests run the program some thousand times.  libtool's wrapper script costs about
# 0.1 s of CPU a run (bash, sed), five times the program's own start and a third of the
# suite; tests/impcontact-uninstalled does what the wrapper does for the uninstalled program
# (the build's library first on the search path) in one exec, and runs src/impcontact
# itself where the build has no shared library.
check_SCRIPTS = tests/impcontact-uninstalled
tests/impcontact-uninstalled: Makefile
	@$(MKDIR_P) tests
	@{ echo '#!/bin/sh'; \
	  echo '# generated by make check: the uninstalled impcontact without the libtool wrapper'; \
	  echo 'p=$(abs_top_builddir)/src/.libs/impcontact$(EXEEXT)'; \
	  echo 'if test -x "$$p"; then'; \
	  echo '  LD_LIBRARY_PATH=$(abs_top_builddir)/.libs$${LD_LIBRARY_PATH:+:$$LD_LIBRARY_PATH}'; \
	  echo '  export LD_LIBRARY_PATH; exec "$$p" "$$@"'; \
	  echo 'fi'; \
	  echo 'exec $(abs_top_builddir)/src/impcontact$(EXEEXT) "$$@"'; } > $@.tmp && \
	chmod +x $@.tmp && mv -f $@.tmp $@
TESTS_ENVIRONMENT = IMPCONTACT=$(abs_top_builddir)/tests/impcontact-uninstalled srcdir=$(abs_top_srcdir) \
	TOP_BUILDDIR=$(abs_top_builddir) MAKE='$(MAKE)'; export IMPCONTACT srcdir TOP_BUILDDIR MAKE;
dist_man_MANS = man/impcontact.1 man/impcontact.5 man/libimpcontact.3
EXTRA_DIST = tests/cli.sh tests/man.sh examples/api-example.c impcontact.pc.in README.md \
	tests/bad-inputs.sh tests/bad-inputs.tsv tests/bad \
	tests/install.sh tests/sweep.sh quickstart.sh bench/fig2-sweep.sh bench/punch-orders.sh bench/explicit-study.sh bench/explicit-estimates.sh bench/corpus-moves.py \
	tests/output.sh tests/premises.sh tests/terminal.sh \
	tests/batch.sh \
	tests/abi.sh tests/version.sh tests/header-functions.sh \
	tests/corpus.sh tests/corpus doc/architecture.md doc/validation.md doc/explicit.md tests/layering.sh

# ------------------------------------------------ theory, completion, docs-check
# doc/theory.md goes to $(docdir); the bash completion to bash-completion's directory
# (configure: --with-bash-completion-dir).
dist_doc_DATA = doc/theory.md CITATION.cff
dist_bashcompletion_DATA = completion/impcontact
EXTRA_DIST += tests/ux.sh tests/completion.sh tests/docs-check.sh tests/docs-lists.sh tests/docs-table.sh tests/tables.sh tests/elastic.sh \
	tests/explicit.sh \
	tests/install-docs.sh
# `make docs-check`: rerun every marked example output of README.md and the man pages and
# compare (also part of `make check`); `make docs-update`: rewrite them from fresh runs.
docs-check: src/impcontact$(EXEEXT) examples/api-example$(EXEEXT)
	IMPCONTACT=$(abs_top_builddir)/src/impcontact srcdir=$(abs_top_srcdir) \
	  TOP_BUILDDIR=$(abs_top_builddir) $(SHELL) $(top_srcdir)/tests/docs-check.sh
docs-update: src/impcontact$(EXEEXT) examples/api-example$(EXEEXT)
	IMPCONTACT=$(abs_top_builddir)/src/impcontact srcdir=$(abs_top_srcdir) \
	  TOP_BUILDDIR=$(abs_top_builddir) $(SHELL) $(top_srcdir)/tests/docs-check.sh --update
.PHONY: docs-check docs-update

# Benchmarks are programs, not tests: `make bench` builds and runs them.
EXTRA_PROGRAMS = bench/bench bench/batch bench/process bench/explicit bench/solve_loop
bench_explicit_SOURCES = bench/explicit.c
bench_explicit_LDADD = libimpcontact.la
bench_solve_loop_SOURCES = bench/solve_loop.c
bench_solve_loop_LDADD = libimpcontact.la
bench_bench_SOURCES = bench/bench.c
bench_bench_LDADD = libimpcontact.la
bench_batch_SOURCES = bench/batch.c
bench_process_SOURCES = bench/process.c
CLEANFILES = $(EXTRA_PROGRAMS) tests/impcontact-uninstalled bench-busy.pid

# The KINSOL clients.  With configure's private KINSOL (--with-sundials-link=static, the default
# where SUNDIALS is built with MPI: see configure.ac) they are compiled as a convenience
# library's objects and linked with src/nonlinear/mpi_null.c and the static SUNDIALS archives into one
# relocatable object whose only global names are ic_* (src/nonlinear/private-sundials.sh).
IC_KINSOL_CLIENTS = src/nonlinear/kinsol_driver.c src/nonlinear/kinsol_driver.h src/nonlinear/nonlinear.h src/level/newton.c src/problem/asymmetric.c src/problem/kind.h
if PRIVATE_SUNDIALS
noinst_LTLIBRARIES = libic_kinsol_clients.la
libic_kinsol_clients_la_SOURCES = $(IC_KINSOL_CLIENTS) src/nonlinear/mpi_null.c
libic_kinsol_clients_la_CFLAGS = $(AM_CFLAGS)
libimpcontact_la_LIBADD += src/kinsol_private.lo
EXTRA_libimpcontact_la_DEPENDENCIES += src/kinsol_private.lo
src/kinsol_private.lo: $(libic_kinsol_clients_la_OBJECTS) $(SUNDIALS_ARCHIVES) $(srcdir)/src/nonlinear/private-sundials.sh
	$(AM_V_GEN)$(SHELL) $(srcdir)/src/nonlinear/private-sundials.sh $@ '$(OBJCOPY)' '$(CC)' -- \
	  $(libic_kinsol_clients_la_OBJECTS) -- $(SUNDIALS_ARCHIVES)
CLEANFILES += src/kinsol_private.lo src/kinsol_private.o src/.libs/kinsol_private.o
# the fuzz harnesses compile the clients and the MPI names with the library's sources
IC_FUZZ_KINSOL = $(libic_kinsol_clients_la_SOURCES)
else
libimpcontact_la_SOURCES += $(IC_KINSOL_CLIENTS)
IC_FUZZ_KINSOL =
endif
EXTRA_DIST += src/nonlinear/private-sundials.sh src/nonlinear/mpi_null.c

# src/basis/mapped_tables.c afresh from the code that computes its tables (after a change to the
# mapped scheme's map parameter or to its Cauchy correction; make check compares them).
mapped-tables: tests/test_mapped_tables$(EXEEXT)
	tests/test_mapped_tables$(EXEEXT) --write > $(srcdir)/src/basis/mapped_tables.c.tmp
	mv $(srcdir)/src/basis/mapped_tables.c.tmp $(srcdir)/src/basis/mapped_tables.c
.PHONY: mapped-tables

# The whole process as a user runs it: the program itself (not libtool's wrapper script) with
# the built library.  BENCH_BUSY=1 keeps the second core busy with a spinning shell meanwhile
# (what a shared machine or a second job does to the BLAS's threads).
IC_BENCH_RUN = LD_LIBRARY_PATH='$(abs_top_builddir)/.libs' ./bench/process$(EXEEXT) 21
bench: bench/bench$(EXEEXT) bench/batch$(EXEEXT) bench/process$(EXEEXT) src/impcontact$(EXEEXT)
	@if [ '$(BENCH_BUSY)' = 1 ]; then sh -c 'while :; do :; done' & echo $$! > bench-busy.pid; \
	  echo "# BENCH_BUSY=1: a spinning shell keeps another core busy"; fi; \
	trap 'test -f bench-busy.pid && kill `cat bench-busy.pid` && rm -f bench-busy.pid' EXIT; \
	. /etc/os-release 2> /dev/null; echo "# $${PRETTY_NAME:-unknown system}, $$(nproc) cores; KINSOL: $(IC_SUNDIALS_LINK) SUNDIALS, BLAS under UMFPACK: $$(readlink -f /usr/lib/*-linux-gnu/libblas.so.3 | head -1)"; \
	$(IC_BENCH_RUN) 'impcontact --version' src/.libs/impcontact$(EXEEXT) --version && \
	$(IC_BENCH_RUN) 'impcontact (the default physical scene)' src/.libs/impcontact$(EXEEXT) && \
	$(MAKE) $(AM_MAKEFLAGS) bench-solves
bench-solves:
	@for i in 1 2 3 4 5 6 7 8 9 10 11; do ./bench/bench$(EXEEXT) --first; done | \
	  sed -n 's/^# first solve in this process ([^)]*): \([0-9.]*\) ms, \([0-9]*\) page faults.*/\1 \2/p' | sort -n | \
	  $(AWK) '{ t[NR] = $$1; f[NR] = $$2 } END { m = int((NR + 1) / 2); printf "# first solve in a fresh process, %d processes: median %s ms (min %s, max %s), %s page faults\n", NR, t[m], t[1], t[NR], f[m] }'
	IC_BENCH_QUICK='$(BENCH_QUICK)' ./bench/bench$(EXEEXT)
	IMPCONTACT=./src/impcontact$(EXEEXT) $(SHELL) $(srcdir)/bench/fig2-sweep.sh $(srcdir)/examples/fig2.scene
	./bench/batch$(EXEEXT) ./src/impcontact$(EXEEXT) $(srcdir)/examples/batch-study.sh $(BATCH_LINES)

# `make bench BATCH_LINES=20000` for a quicker batch-throughput run (default 100000 lines);
# BENCH_QUICK=1 leaves out the stress matrix's "before" column (5 of the bench's 6 minutes).
BATCH_LINES = 100000
.PHONY: bench bench-solves

# `make bench-python`: the Python package's per-call overhead and batch throughput
# (bench/python_bench.py; PY_BENCH_LINES cells, PY_BENCH_REPEATS runs each).
PY_BENCH_LINES = 10000
PY_BENCH_REPEATS = 3
bench-python: bench/solve_loop$(EXEEXT) src/impcontact$(EXEEXT) all
	PYTHONPATH='$(abs_top_builddir)/python' LD_LIBRARY_PATH='$(abs_top_builddir)/.libs' '$(PYTHON)' \
	  $(srcdir)/bench/python_bench.py '$(abs_top_builddir)/src/.libs/impcontact$(EXEEXT)' \
	  '$(abs_top_builddir)/bench/.libs/solve_loop$(EXEEXT)' $(srcdir)/examples/batch-study.sh \
	  $(PY_BENCH_LINES) $(PY_BENCH_REPEATS)
.PHONY: bench-python

# `make symbols`: rewrite debian/libimpcontact0.symbols from include/impcontact.h after a
# public function was added (tests/abi.sh fails until the two agree).
symbols:
	$(SHELL) $(srcdir)/debian/update-symbols
.PHONY: symbols

# ------------------------------------------------------- figures and report
# `make figures`: the paper's figures, the load-width curve and a physical
# pressure profile, from the scenes in examples/, drawn by gnuplot into doc/.
# `make report`: the work-precision diagram (error against run time, all three methods).
FIGURE_SCENES = fig2 fig3 load-width
# Punches other than the cylinder: the pressure beside the same punch's on a plane boundary
# (examples/punch.gp), one doc/SCENE.png each.
FIGURE_PUNCH_SCENES = fretting-pad wedge sharp-flat tilted-cylinder moment-flat
EXAMPLE_FILES = examples/README.md examples/fig2.scene examples/fig3.scene \
	examples/steel.scene examples/measured.scene examples/measured.tab examples/winkler.scene \
	examples/load-width.scene examples/fretting-pad.scene examples/wedge.scene examples/sharp-flat.scene \
	examples/tilted-cylinder.scene examples/moment-flat.scene examples/elastic-punch.scene examples/punch.gp \
	examples/fig2.gp examples/fig3.gp examples/load-width.gp \
	examples/pressure.gp examples/work-precision.gp examples/explicit.gp \
	examples/batch-study.sh examples/batch-slurm.sh examples/batch-parallel.sh \
	examples/batch-example.c
EXTRA_DIST += $(EXAMPLE_FILES) doc/fig2.png doc/fig3.png doc/load-width.png \
	doc/pressure.png doc/work-precision.png doc/explicit.png $(FIGURE_PUNCH_SCENES:%=doc/%.png)

if HAVE_GNUPLOT
figures: src/impcontact$(EXEEXT)
	@$(MKDIR_P) doc
	@for f in $(FIGURE_SCENES); do \
	  echo "  FIGURE   doc/$$f.png"; \
	  ./src/impcontact$(EXEEXT) --no-progress --format=tsv $(srcdir)/examples/$$f.scene > doc/$$f.tsv && \
	  case $$f in load-width) n='steel, sine micro-undulations';; *) n=;; esac; \
	  $(GNUPLOT) -e "in='doc/$$f.tsv'; out='doc/$$f.png'; name='$$n'" $(srcdir)/examples/$$f.gp || exit 1; \
	done
	@echo "  FIGURE   doc/pressure.png"
	@./src/impcontact$(EXEEXT) --format=tsv -s output.points=201 $(srcdir)/examples/steel.scene > doc/pressure.tsv && \
	  $(GNUPLOT) -e "in='doc/pressure.tsv'; out='doc/pressure.png'; name='steel, P = 1e5 N/m'" $(srcdir)/examples/pressure.gp
	@echo "  FIGURE   doc/explicit.png"
	@./src/impcontact$(EXEEXT) --no-progress -q --explicit --format=tsv -s output.pressure=yes -s explicit.load_curve=0 \
	  > doc/explicit.tsv && \
	  $(GNUPLOT) -e "in='doc/explicit.tsv'; out='doc/explicit.png'; name='default steel scene, P = 1e5 N/m'" \
	  $(srcdir)/examples/explicit.gp
	@for f in $(FIGURE_PUNCH_SCENES); do \
	  echo "  FIGURE   doc/$$f.png"; \
	  ./src/impcontact$(EXEEXT) --no-progress -q --format=tsv -s output.points=401 $(srcdir)/examples/$$f.scene > doc/$$f.tsv && \
	  $(GNUPLOT) -e "in='doc/$$f.tsv'; out='doc/$$f.png'; name='$$f'" \
	    $$(case $$f in wedge) echo "-e ymax=6000";; sharp-flat) echo "-e ymax=1500";; esac) $(srcdir)/examples/punch.gp || exit 1; \
	done

report: src/impcontact$(EXEEXT)
	@$(MKDIR_P) doc
	@echo "  REPORT   doc/work-precision.png"
	@./src/impcontact$(EXEEXT) --convergence --format=tsv -s model.alpha0=0.5 -s model.beta0=2 \
	  > doc/convergence.tsv && \
	  $(GNUPLOT) -e "in='doc/convergence.tsv'; out='doc/work-precision.png'" \
	  $(srcdir)/examples/work-precision.gp
else
figures report:
	@echo "gnuplot was not found at configure time: install it (Debian: apt-get install gnuplot-nox)"
	@echo "and run ./configure again."; exit 1
endif
.PHONY: figures report
CLEANFILES += doc/*.tsv

# ---------------------------------------------------------- reliability
# `make fuzz` builds the libFuzzer harnesses (clang -fsanitize=fuzzer,address,undefined, the
# library's sources compiled in) and runs both for FUZZ_SECONDS each, side by side:
#   make fuzz                      # 60 s each
#   make fuzz FUZZ_SECONDS=600
# New corpus entries accumulate in tests/fuzz/work_* of the build tree (rm -rf them to start
# afresh); crashes land in tests/fuzz/artifacts/.  See tests/fuzz/run.sh.
FUZZ_SECONDS = 60
FUZZ_CC = clang
FUZZ_CFLAGS = -g -O1 -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=undefined \
	-fno-omit-frame-pointer
fuzz:
	@srcs=; for f in $(libimpcontact_la_SOURCES) $(IC_FUZZ_KINSOL); do \
	  case $$f in *.c) srcs="$$srcs $(abs_top_srcdir)/$$f";; esac; done; \
	FUZZ_CC='$(FUZZ_CC)' FUZZ_CFLAGS='$(FUZZ_CFLAGS)' FUZZ_SECONDS='$(FUZZ_SECONDS)' \
	FUZZ_CPPFLAGS='-I$(abs_top_builddir) -I$(abs_top_srcdir)/include -I$(abs_top_srcdir)/src $(GSL_CFLAGS) $(SUNDIALS_CFLAGS) $(UMFPACK_CFLAGS)' \
	FUZZ_LIBS='$(SUNDIALS_LIBS) $(SUNDIALS_ARCHIVES) $(UMFPACK_LIBS) $(GSL_LIBS) -lm' FUZZ_SOURCES="$$srcs" \
	FUZZ_SRCDIR='$(abs_top_srcdir)' FUZZ_OUTDIR='$(abs_top_builddir)/tests/fuzz' \
	$(SHELL) $(top_srcdir)/tests/fuzz/run.sh

# `make check-valgrind`: the test programs and a few CLI runs under valgrind (not part of
# `make check`: slow).  Needs a build without --enable-sanitizers.  VALGRIND_SKIP leaves out
# test programs too slow under valgrind (test_honesty: some 15 s natively; test_stress, half a
# second since the mapped scheme takes its stiff cells, runs; test_punch_profiles takes about
# 3 minutes; test_complete, some 17 s natively, and test_punch_orders, solves up to n = 2048,
# are skipped too: their code paths run under valgrind as CLI runs of examples/sharp-flat.scene
# in tests/valgrind.sh); `make check-valgrind VALGRIND_SKIP=` runs them all.
VALGRIND_SKIP = tests/test_honesty tests/test_complete tests/test_punch_orders
check-valgrind: $(check_PROGRAMS) src/impcontact$(EXEEXT)
	@if test "x$(VALGRIND)" = xno; then \
	  echo "check-valgrind: valgrind not found (apt-get install valgrind)" >&2; exit 1; fi
	@if test -n "$(SAN_CFLAGS)"; then \
	  echo "check-valgrind: this build uses --enable-sanitizers; valgrind needs a plain build" >&2; \
	  exit 1; fi
	@progs=; for p in $(check_PROGRAMS); do \
	  case " $(VALGRIND_SKIP) " in *" $$p "*) echo "check-valgrind: skipping $$p (VALGRIND_SKIP)";; \
	  *) progs="$$progs $$p";; esac; done; \
	VALGRIND='$(VALGRIND)' LIBTOOL='$(LIBTOOL)' IMPCONTACT=$(abs_top_builddir)/src/impcontact \
	  srcdir=$(abs_top_srcdir) $(SHELL) $(top_srcdir)/tests/valgrind.sh $$progs

.PHONY: fuzz check-valgrind
CLEANFILES += tests/fuzz/fuzz_scene tests/fuzz/fuzz_table
EXTRA_DIST += tests/fuzz-replay.sh tests/valgrind.sh tests/fuzz/run.sh tests/fuzz/fuzz_scene.c \
	tests/fuzz/fuzz_table.c tests/fuzz/scene.dict tests/fuzz/corpus_scene tests/fuzz/corpus_table \
	tests/fuzz/tables tests/fuzz/regressions

# ------------------------------------------------------------- the Python package
# python/impcontact: the C extension _impcontact over the public API (linked to the library,
# no second copy of the solver) and the Python layer.  Installed into PYTHON_DIR/impcontact
# (configure), the extension under the interpreter's own name (_impcontact.cpython-311-...so).
# In the build tree python/ is importable: all-local links the built extension (and, in a
# VPATH build, the Python files) into python/impcontact, and impcontact -> python/impcontact
# at the top, so from the top of the build tree
#   python3 -c 'import impcontact; print(impcontact.solve().a0)'
# runs the freshly built library (the extension's run path names .libs), and from anywhere
# with PYTHONPATH=BUILDDIR/python.
PY_FILES = python/impcontact/__init__.py python/impcontact/__init__.pyi python/impcontact/py.typed
PY_TESTS = python/tests/conftest.py python/tests/test_solve.py python/tests/test_batch.py \
	python/tests/test_sweep.py python/tests/test_docs.py python/tests/test_corpus.py \
	python/tests/test_memory.py python/tests/test_example.py
EXTRA_DIST += $(PY_FILES) $(PY_TESTS) python/impcontact/_impcontact.c python/setup.py python/pyproject.toml \
	python/README.md tests/python.sh examples/python/load_width.py bench/python_bench.py bench/solve_loop.c
if HAVE_PYTHON
pyimpcontactdir = $(PYTHON_DIR)/impcontact
pyimpcontact_LTLIBRARIES = python/impcontact/_impcontact.la
pyimpcontact_DATA = $(PY_FILES)
pyexampledir = $(docdir)/examples/python
pyexample_DATA = examples/python/load_width.py
python_impcontact__impcontact_la_SOURCES = python/impcontact/_impcontact.c
python_impcontact__impcontact_la_CFLAGS = $(AM_CFLAGS) $(PYTHON_CFLAGS)
python_impcontact__impcontact_la_LDFLAGS = -module -avoid-version -shared -export-symbols-regex '^PyInit__impcontact$$' \
	$(AM_LDFLAGS)
python_impcontact__impcontact_la_LIBADD = libimpcontact.la
all-local: python/impcontact/_impcontact.la
	@cd python/impcontact && rm -f '_impcontact$(PYTHON_EXT_SUFFIX)' && \
	  $(LN_S) .libs/_impcontact.so '_impcontact$(PYTHON_EXT_SUFFIX)'
	@if test '$(abs_srcdir)' != '$(abs_builddir)'; then for f in $(PY_FILES); do \
	  rm -f "$$f"; $(LN_S) '$(abs_srcdir)'/"$$f" "$$f"; done; fi
	@test -e impcontact || $(LN_S) python/impcontact impcontact
clean-local:
	rm -f 'python/impcontact/_impcontact$(PYTHON_EXT_SUFFIX)'
	if test -h impcontact; then rm -f impcontact; fi
	if test '$(abs_srcdir)' != '$(abs_builddir)'; then rm -f $(PY_FILES); fi
	rm -rf python/impcontact/__pycache__ python/tests/__pycache__ python/.pytest_cache
# the interpreter's name for the extension, and no libtool archive among Python's modules
install-data-hook:
	cd '$(DESTDIR)$(pyimpcontactdir)' && mv -f _impcontact.so '_impcontact$(PYTHON_EXT_SUFFIX)' && rm -f _impcontact.la
uninstall-hook:
	rm -f '$(DESTDIR)$(pyimpcontactdir)/_impcontact$(PYTHON_EXT_SUFFIX)'
endif
TESTS_ENVIRONMENT += PYTHON='$(PYTHON)' PYTHON_EXT_SUFFIX='$(PYTHON_EXT_SUFFIX)' IC_SAN_CFLAGS='$(SAN_CFLAGS)'; \
	export PYTHON PYTHON_EXT_SUFFIX IC_SAN_CFLAGS;

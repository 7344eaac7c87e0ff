/* src/cli/cli.h — what the command-line tool's files share.  They are compiled into
 * the program only, never into the library, and use include/impcontact.h alone. */
#ifndef IC_CLI_H
#define IC_CLI_H

/* Exit status: 0 success, 1 no trustworthy answer (solver failure, tolerance
 * not met, ill-conditioning), 2 usage or input error, or an output that cannot
 * be written. */
enum { EXIT_SOLVER = 1, EXIT_USAGE = 2 };

/* The name messages start with (not argv[0]: under libtool that is the wrapper's path). */
extern const char prog[];

#endif

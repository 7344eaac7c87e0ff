/* tests/test_messages.c — what library callers read: origins in ic_scene_set messages,
 * suggestions, all missing keys at once, choice-key sweeps through the API. */
#include <stdio.h>
#include <string.h>

#include "impcontact.h"
#include "tap.h"

static int starts(const char *s, const char *prefix) { return !strncmp(s, prefix, strlen(prefix)); }

int main(void) {
  ic_scene *sc = NULL;
  if (ic_scene_new(&sc)) return 1;

  /* A library caller is not the CLI: no "-s:" in its messages. */
  int st = ic_scene_set(sc, "surface.amp", "1e-6");
  const char *m = ic_scene_message(sc);
  tap_ok(st == IC_EINVAL && starts(m, "ic_scene_set: surface.amp = 1e-6: unknown key") &&
             strstr(m, "(did you mean surface.amplitude?)"),
         "ic_scene_set names itself and suggests by prefix: %s", m);
  st = ic_scene_set_origin(sc, "P", "1", "config.ini:12");
  m = ic_scene_message(sc);
  tap_ok(st == IC_EINVAL && starts(m, "config.ini:12: P = 1: unknown key (did you mean load.P?)"),
         "ic_scene_set_origin names the caller's origin; a key without its section: %s", m);
  st = ic_scene_set_origin(sc, "material.nu", "2", "-s");
  m = ic_scene_message(sc);
  tap_ok(st == IC_EINVAL && starts(m, "-s: material.nu = 2: out of range"), "origin \"-s\" as the CLI passes it: %s", m);
  tap_ok(ic_scene_set(sc, "material.nu", "0.3") == IC_OK, "a valid ic_scene_set still succeeds");

  /* several missing keys in one message */
  ic_result *r = NULL;
  st = ic_solve(sc, &r);
  m = ic_result_message(r);
  tap_ok(st == IC_EINVAL && strstr(m, "missing keys:") && strstr(m, "material.E") &&
             strstr(m, "punch.R") && strstr(m, "load.P"),
         "one message for all missing keys: %s", m);
  ic_result_free(r);

  /* choice keys in sweeps, and their values listed for completion */
  ic_scene *s2 = NULL;
  if (ic_scene_new(&s2) || ic_scene_load_default(s2)) return 1;
  st = ic_scene_add_sweep(s2, "surface.profile", "sine, triangle");
  tap_ok(st == IC_OK && ic_scene_sweep_count(s2) == 1, "ic_scene_add_sweep takes a list of choices (%s)",
         ic_scene_message(s2));
  st = ic_scene_add_sweep(s2, "surface.shape", "0:1:2");
  m = ic_scene_message(s2);
  tap_ok(st == IC_EINVAL && starts(m, "ic_scene_add_sweep: sweep surface.shape = 0:1:2: a choice key"),
         "a range for a choice key is refused, naming the call: %s", m);
  size_t k = 0;
  while (ic_scene_key_name(k) && strcmp(ic_scene_key_name(k), "surface.decay")) k++;
  tap_ok(ic_scene_key_choices(k, 0) && !strcmp(ic_scene_key_choices(k, 2), "sinh") &&
             !ic_scene_key_choices(k, 3) && !strcmp(ic_scene_key_unit(k), ""),
         "ic_scene_key_choices lists surface.decay's values");
  ic_scene_free(s2);
  ic_scene_free(sc);
  return tap_done();
}

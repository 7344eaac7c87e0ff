/* examples/batch-example.c — a batch through the library: lam for ten values of alpha0
 * (beta0 = 2), solved on two threads, printed in input order. */
#include <stdio.h>

#include <impcontact.h>

typedef struct {
  int i, n;
  char value[32];
  const char *key[1], *val[1];
} study;

/* The next override set: model.alpha0 = 0.2, 0.4, ..., its text also the id. */
static int next(void *data, ic_batch_item *item) {
  study *s = data;
  if (s->i == s->n) return 0;
  snprintf(s->value, sizeof s->value, "%g", 0.2 * ++s->i);
  s->key[0] = "model.alpha0";
  s->val[0] = s->value;
  item->id = s->value;
  item->where = NULL;
  item->n = 1;
  item->keys = s->key;
  item->values = s->val;
  item->error = NULL;
  return 1;
}

static int print(void *data, const ic_batch_outcome *o) {
  double lam;
  (void)data;
  if (o->status)
    printf("alpha0 = %s: %s\n", o->id, o->message);
  else if (ic_result_get(o->result, "lam", &lam) == IC_OK)
    printf("alpha0 = %-4s lam = %.10f\n", o->id, lam);
  return IC_OK;
}

int main(void) {
  ic_scene *base = NULL;
  char msg[1024];
  study s = {0, 10, "", {NULL}, {NULL}};
  ic_batch_options opt = {2, 0}; /* two threads, the default queue */
  int st = ic_scene_new(&base);
  if (st == IC_OK) st = ic_scene_read_string(base, "[model]\nalpha0 = 1\nbeta0 = 2\n", "<base>");
  if (st == IC_OK) st = ic_batch_run(base, next, &s, print, NULL, &opt, msg, sizeof msg);
  else snprintf(msg, sizeof msg, "%s", ic_scene_message(base));
  if (st) fprintf(stderr, "batch-example: %s\n", msg);
  ic_scene_free(base);
  return st ? 1 : 0;
}

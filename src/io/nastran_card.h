/* Building one Nastran bulk-data card field by field and writing it in the
 * fixed small (8-column) or large (16-column) format with continuations.
 * Internal to src/io. A field that cannot fit (an integer over 8 digits, a
 * string too long) marks the card; nas_card_write then writes nothing and
 * returns FV_ERR_LIMIT. */
#ifndef FLEXVLM_IO_NASTRAN_CARD_H
#define FLEXVLM_IO_NASTRAN_CARD_H

#include <stdio.h>

#include "flexvlm/nastran.h"

typedef struct {
    char name[9];
    int large;        /* 1: 16-column fields */
    int n, cap;
    char (*f)[17];
    int overflow, nomem;
} nas_card;

int nas_card_init(nas_card *c, const char *name);
void nas_int(nas_card *c, long v);
void nas_real(nas_card *c, double v);
void nas_str(nas_card *c, const char *v);
void nas_blank(nas_card *c);
/* Writes and frees the card's fields. */
int nas_card_write(FILE *f, nas_card *c);

#endif

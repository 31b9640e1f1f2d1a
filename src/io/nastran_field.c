/* Fixed-field Nastran numbers and cards (see nastran_card.h). Reals: of
 * the forms that fit the field (fixed point, or mantissa with a signed
 * exponent and no 'E', as the Quick Reference allows), the one that reads
 * back closest to the value; a real always has a decimal point, or Nastran
 * takes it for an integer. */
#include "nastran_card.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

/* The value a Nastran real string means (1.5-3 = 1.5e-3). */
static double read_back(const char *s)
{
    char buf[40];
    size_t n = 0;
    for (size_t i = 0; s[i] && n + 2 < sizeof buf; i++) {
        if (i > 0 && (s[i] == '+' || s[i] == '-') && s[i - 1] != 'E' && s[i - 1] != 'e')
            buf[n++] = 'E';
        buf[n++] = s[i];
    }
    buf[n] = '\0';
    return strtod(buf, NULL);
}

/* Fixed point with p decimals, "0." shortened to "."; 0 if it does not fit. */
static int fixed_form(double v, int p, int width, char *out)
{
    char buf[400];
    int n = snprintf(buf, sizeof buf, "%#.*f", p, v);
    if (n < 0 || n >= (int)sizeof buf)
        return 0;
    char *s = buf;
    if (s[0] == '0' && s[1] == '.')
        s++;
    else if (s[0] == '-' && s[1] == '0' && s[2] == '.') {
        s[1] = '-';
        s++;
    }
    if ((int)strlen(s) > width)
        return 0;
    strcpy(out, s);
    return 1;
}

/* Mantissa with p decimals and an exponent without 'E': 1.2345-5, -6.02+23. */
static int exp_form(double v, int p, int width, char *out)
{
    char buf[64], s[80];
    snprintf(buf, sizeof buf, "%#.*e", p, v);
    char *e = strchr(buf, 'e');
    if (!e)
        return 0;
    int ex = atoi(e + 1);
    *e = '\0';
    int n = snprintf(s, sizeof s, "%s%c%d", buf, ex < 0 ? '-' : '+', abs(ex));
    if (n > width)
        return 0;
    strcpy(out, s);
    return 1;
}

/* Of every form that fits, the one closest to v; among equally close ones
 * the shortest (10. rather than 10.00000), fixed point first. */
int fv_nastran_real(double v, int width, char *out)
{
    if (!isfinite(v) || width < 7 || width > 16)
        return -1;
    if (v == 0.0) {
        strcpy(out, "0.");
        return 0;
    }
    double best_err = INFINITY;
    size_t best_len = 0;
    for (int form = 0; form < 2; form++)
        for (int p = 0; p <= width; p++) {
            char s[40];
            if (!(form == 0 ? fixed_form(v, p, width, s) : exp_form(v, p, width, s)))
                continue;
            double e = fabs(read_back(s) - v);
            size_t len = strlen(s);
            if (e < best_err || (e == best_err && len < best_len)) {
                best_err = e;
                best_len = len;
                strcpy(out, s);
            }
        }
    return best_len > 0 ? 0 : -1;
}

/* ---- cards ---- */

int nas_card_init(nas_card *c, const char *name)
{
    memset(c, 0, sizeof *c);
    snprintf(c->name, sizeof c->name, "%s", name);
    return 0;
}

static char *slot(nas_card *c)
{
    if (c->n == c->cap) {
        int cap = c->cap ? 2 * c->cap : 16;
        char(*f)[17] = realloc(c->f, (size_t)cap * sizeof *f);
        if (!f) {
            c->nomem = 1;
            return NULL;
        }
        c->f = f;
        c->cap = cap;
    }
    return c->f[c->n++];
}

void nas_int(nas_card *c, long v)
{
    char *s = slot(c);
    if (!s)
        return;
    if (v < -9999999 || v > 99999999) {
        c->overflow = 1;
        s[0] = '\0';
        return;
    }
    snprintf(s, 17, "%ld", v);
}

void nas_real(nas_card *c, double v)
{
    char *s = slot(c);
    /* Large fields keep one blank column, so neighbours never touch. */
    if (s && fv_nastran_real(v, c->large ? 15 : 8, s) != 0) {
        c->overflow = 1;
        s[0] = '\0';
    }
}

void nas_str(nas_card *c, const char *v)
{
    char *s = slot(c);
    if (!s)
        return;
    if (strlen(v) > (c->large ? 16u : 8u))
        c->overflow = 1;
    snprintf(s, 17, "%s", v);
}

void nas_blank(nas_card *c) { nas_str(c, ""); }

/* Small field: name in columns 1-8, eight 8-column fields, continuation
 * lines starting "+". Large field: "NAME*", four 16-column fields,
 * continuations starting "*". Trailing blanks of a line are dropped. */
int nas_card_write(FILE *f, nas_card *c)
{
    int rc = c->nomem ? FV_ERR_NOMEM : c->overflow ? FV_ERR_LIMIT : FV_OK;
    if (rc == FV_OK) {
        int per = c->large ? 4 : 8, w = c->large ? 16 : 8;
        char line[100];
        for (int k = 0; k == 0 || k < c->n; k += per) {
            int len;
            if (k == 0)
                len = snprintf(line, sizeof line, c->large ? "%s*" : "%s", c->name);
            else
                len = snprintf(line, sizeof line, "%s", c->large ? "*" : "+");
            for (; len < 8; len++)
                line[len] = ' ';
            for (int i = k; i < k + per && i < c->n; i++)
                len += snprintf(line + len, sizeof line - (size_t)len, "%-*s", w, c->f[i]);
            while (len > 0 && line[len - 1] == ' ')
                line[--len] = '\0';
            line[len] = '\0';
            fprintf(f, "%s\n", line);
        }
    }
    free(c->f);
    c->f = NULL;
    c->n = c->cap = 0;
    return rc;
}

/* Case JSON reader: defaults, every key read back, the examples load, and
 * every rejection (unknown keys, wrong types, missing keys, non-finite
 * numbers, impossible geometry, bad enums, limits) returns the right code
 * with a message naming the key path. */
#include "fvtest.h"
#include "flexvlm/flexvlm.h"

#include <stdlib.h>
#include <string.h>

/* Two regions with an elastic axis, a structure and a coupling block. */
static const char *BASE =
    "{\n"
    " \"name\": \"base\", \"description\": \"test case\",\n"
    " \"wing\": {\"regions\": [\n"
    "   {\"root_le\": [0, 0.5, 0], \"root_te\": [2, 0.5, 0], \"tip_le\": [0.5, 2, 0.1], \"tip_te\": [2, 2, 0.1],\n"
    "    \"n_span\": 3, \"elastic_axis\": {\"root\": [0.8, 0.5, 0], \"tip\": [1.1, 2, 0.1]}},\n"
    "   {\"root_le\": [0.5, 2, 0.1], \"root_te\": [2, 2, 0.1], \"tip_le\": [1, 4, 0.3], \"tip_te\": [2, 4, 0.3],\n"
    "    \"n_span\": 5, \"elastic_axis\": {\"root\": [1.1, 2, 0.1], \"tip\": [1.4, 4, 0.3]}}],\n"
    "   \"n_chord\": 4, \"root_gap\": \"dummy\", \"span_spacing\": \"cosine\"},\n"
    " \"reference\": {\"area\": 10, \"chord\": 1.25, \"span\": 8},\n"
    " \"flow\": {\"speed\": 30, \"density\": 1.2, \"alpha_deg\": 3, \"beta_deg\": 0, \"cd0\": 0.01, \"mach\": 0.3},\n"
    " \"weight\": 500,\n"
    " \"solver\": {\"loads\": \"kj\", \"tip_correction\": false, \"geometry_tolerance\": 1e-9},\n"
    " \"structure\": {\"model\": \"beam\", \"elements\": 12, \"EA\": 1e8, \"GJ\": [1e4, 2e4], \"EI_flap\": 3e4,\n"
    "   \"EI_chord\": 4e5, \"mass_per_length\": [2, 1], \"mass_offset\": 0.05, \"axis_chord_fraction\": 0.4,\n"
    "   \"gravity\": 9.81},\n"
    " \"coupling\": {\"increments\": 3, \"max_iterations\": 40, \"min_iterations\": 2, \"tolerance\": 1e-7,\n"
    "   \"abs_tolerance\": 1e-9, \"acceleration\": \"iqn-ils\", \"relaxation\": 0.3, \"iqn_reuse\": 2,\n"
    "   \"divergence_factor\": 50}\n"
    "}\n";

/* BASE with the first occurrence of `from` replaced by `to`. */
static char *mutate(const char *from, const char *to)
{
    const char *at = strstr(BASE, from);
    if (!at) {
        fprintf(stderr, "test bug: \"%s\" not in BASE\n", from);
        exit(2);
    }
    size_t n = strlen(BASE) - strlen(from) + strlen(to) + 1;
    char *s = malloc(n);
    size_t pre = (size_t)(at - BASE);
    memcpy(s, BASE, pre);
    strcpy(s + pre, to);
    strcat(s, at + strlen(from));
    return s;
}

static void reject(const char *from, const char *to, int code, const char *key)
{
    char *text = mutate(from, to);
    fv_case c;
    fv_error e;
    fv_error_clear(&e);
    int rc = fv_case_parse_json(text, &c, &e);
    int ok = rc == code && strstr(e.msg, key) != NULL;
    fvt_check_(ok, __FILE__, __LINE__, key);
    if (!ok)
        fprintf(stderr, "  mutation \"%s\" -> \"%s\": rc %d (want %d), msg \"%s\" (want \"%s\")\n", from, to, rc, code,
                e.msg, key);
    if (rc == FV_OK)
        fv_case_free(&c);
    free(text);
}

static void test_base(void)
{
    fv_case c;
    fv_error e;
    int rc = fv_case_parse_json(BASE, &c, &e);
    FVT_CHECK(rc == FV_OK);
    if (rc) {
        fprintf(stderr, "  %s\n", e.msg);
        return;
    }
    FVT_CHECK(strcmp(c.name, "base") == 0);
    FVT_CHECK(c.n_regions == 2 && c.n_chord == 4);
    FVT_CHECK(c.regions[1].n_span == 5 && c.regions[0].has_elastic_axis && c.regions[1].has_elastic_axis);
    FVT_NEAR(c.regions[0].tip_le[2], 0.1, 0.0);
    FVT_NEAR(c.regions[1].ea_tip[0], 1.4, 0.0);
    FVT_CHECK(c.root_gap == FV_ROOT_GAP_DUMMY && c.solver.span_spacing == FV_SPACING_COSINE);
    FVT_NEAR(c.s_ref, 10, 0); FVT_NEAR(c.c_ref, 1.25, 0); FVT_NEAR(c.b_ref, 8, 0);
    FVT_NEAR(c.flow.speed, 30, 0); FVT_NEAR(c.flow.density, 1.2, 0); FVT_NEAR(c.flow.alpha_deg, 3, 0);
    FVT_NEAR(c.flow.beta_deg, 0, 0); FVT_NEAR(c.flow.mach, 0.3, 0); FVT_NEAR(c.flow.cd0, 0.01, 0); FVT_NEAR(c.weight, 500, 0);
    FVT_CHECK(c.solver.loads == FV_LOADS_KJ && c.solver.tip_correction == 0);
    FVT_NEAR(c.solver.geometry_tolerance, 1e-9, 0);
    FVT_CHECK(c.has_structure && c.structure.model == FV_STRUCT_BEAM && c.structure.elements == 12);
    FVT_NEAR(c.structure.sections[0].EA, 1e8, 0); FVT_NEAR(c.structure.sections[1].EA, 1e8, 0);
    FVT_NEAR(c.structure.sections[0].GJ, 1e4, 0); FVT_NEAR(c.structure.sections[1].GJ, 2e4, 0);
    FVT_NEAR(c.structure.sections[1].EI_flap, 3e4, 0); FVT_NEAR(c.structure.sections[0].EI_chord, 4e5, 0);
    FVT_NEAR(c.structure.sections[1].mass_per_length, 1, 0); FVT_NEAR(c.structure.sections[0].mass_offset, 0.05, 0);
    FVT_NEAR(c.structure.axis_chord_fraction, 0.4, 0); FVT_NEAR(c.structure.gravity, 9.81, 0);
    FVT_CHECK(c.has_coupling && c.coupling.increments == 3 && c.coupling.max_iterations == 40);
    FVT_CHECK(c.coupling.min_iterations == 2 && c.coupling.acceleration == FV_ACCEL_IQN_ILS && c.coupling.iqn_reuse == 2);
    FVT_NEAR(c.coupling.tolerance, 1e-7, 0); FVT_NEAR(c.coupling.abs_tolerance, 1e-9, 0);
    FVT_NEAR(c.coupling.relaxation, 0.3, 0); FVT_NEAR(c.coupling.divergence_factor, 50, 0);

    fv_case d;
    FVT_CHECK(fv_case_copy(&d, &c, &e) == FV_OK);
    FVT_CHECK(d.regions != c.regions && d.structure.sections != c.structure.sections);
    FVT_CHECK(memcmp(d.regions, c.regions, 2 * sizeof *c.regions) == 0);
    FVT_NEAR(d.structure.sections[1].GJ, 2e4, 0);
    fv_case_free(&d);
    fv_case_free(&c);
}

static void test_defaults(void)
{
    const char *text =
        "{\"wing\": {\"regions\": [{\"root_le\": [0,0,0], \"root_te\": [1,0,0], \"tip_le\": [0,1,0], \"tip_te\": [1,1,0],"
        " \"n_span\": 4}], \"n_chord\": 3},"
        " \"reference\": {\"area\": 2, \"chord\": 1, \"span\": 2}, \"flow\": {\"speed\": 10, \"density\": 1.225, \"alpha_deg\": 2},"
        " \"structure\": {\"model\": \"calculix\", \"thickness\": 0.002, \"E\": 7e10}, \"coupling\": {}}";
    fv_case c;
    fv_error e;
    int rc = fv_case_parse_json(text, &c, &e);
    FVT_CHECK(rc == FV_OK);
    if (rc) {
        fprintf(stderr, "  %s\n", e.msg);
        return;
    }
    FVT_CHECK(strcmp(c.name, "case") == 0);
    FVT_CHECK(c.root_gap == FV_ROOT_GAP_NONE && c.solver.span_spacing == FV_SPACING_UNIFORM);
    FVT_CHECK(c.solver.loads == FV_LOADS_TND6142 && c.solver.tip_correction == 1);
    FVT_NEAR(c.solver.geometry_tolerance, 0, 0);
    FVT_NEAR(c.flow.beta_deg, 0, 0); FVT_NEAR(c.flow.cd0, 0, 0); FVT_NEAR(c.weight, 0, 0);
    FVT_CHECK(!c.regions[0].has_elastic_axis);
    FVT_CHECK(c.structure.model == FV_STRUCT_CALCULIX && c.structure.elements == 4);
    FVT_NEAR(c.structure.sections[0].nu, 0.3, 0); FVT_NEAR(c.structure.sections[0].density, 0, 0);
    FVT_CHECK(c.has_coupling && c.coupling.increments == 1 && c.coupling.max_iterations == 50);
    FVT_CHECK(c.coupling.acceleration == FV_ACCEL_AITKEN && c.coupling.min_iterations == 1);
    fv_case_free(&c);

    /* A number as root_gap is the y of the symmetry plane. */
    char *t2 = mutate("\"root_gap\": \"dummy\"", "\"root_gap\": 0.25");
    FVT_CHECK(fv_case_parse_json(t2, &c, &e) == FV_OK);
    FVT_CHECK(c.root_gap == FV_ROOT_GAP_OFFSET);
    FVT_NEAR(c.y_offset, 0.25, 0);
    fv_case_free(&c);
    free(t2);
}

static void test_rejections(void)
{
    /* Unknown keys at every level, and duplicates. */
    reject("\"weight\"", "\"wieght\"", FV_ERR_INVALID, "wieght: unknown key");
    reject("\"n_chord\"", "\"nchord\"", FV_ERR_INVALID, "wing.nchord: unknown key");
    reject("\"n_span\": 5", "\"n_span\": 5, \"twist\": 1", FV_ERR_INVALID, "wing.regions[1].twist: unknown key");
    reject("\"tip\": [1.1, 2, 0.1]}", "\"tip\": [1.1, 2, 0.1], \"mid\": [0,0,0]}", FV_ERR_INVALID,
           "wing.regions[0].elastic_axis.mid: unknown key");
    reject("\"chord\": 1.25", "\"chord\": 1.25, \"mac\": 1", FV_ERR_INVALID, "reference.mac: unknown key");
    reject("\"cd0\": 0.01", "\"cd0\": 0.01, \"mahc\": 0.3", FV_ERR_INVALID, "flow.mahc: unknown key");
    /* Sideslip (symmetric half-model) and non-subsonic Mach are refused. */
    reject("\"beta_deg\": 0", "\"beta_deg\": 30", FV_ERR_INVALID, "flow.beta_deg: sideslip 30 deg cannot be represented");
    reject("\"mach\": 0.3", "\"mach\": 1.0", FV_ERR_INVALID, "flow.mach: 1 is not subsonic");
    reject("\"mach\": 0.3", "\"mach\": -0.2", FV_ERR_INVALID, "flow.mach: must be a finite number >= 0");
    reject("\"loads\": \"kj\"", "\"load\": \"kj\"", FV_ERR_INVALID, "solver.load: unknown key");
    reject("\"gravity\": 9.81", "\"gravity\": 9.81, \"G\": 1", FV_ERR_INVALID, "structure.G: unknown key");
    reject("\"iqn_reuse\"", "\"reuse\"", FV_ERR_INVALID, "coupling.reuse: unknown key");
    reject("\"weight\": 500", "\"weight\": 500, \"weight\": 600", FV_ERR_INVALID, "weight: duplicate key");
    reject("\"gravity\": 9.81", "\"gravity\": 9.81, \"thickness\": 0.01", FV_ERR_INVALID, "structure.thickness: not a key of model");

    /* Wrong types. */
    reject("\"tip_le\": [0.5, 2, 0.1]", "\"tip_le\": [0.5, 2]", FV_ERR_INVALID,
           "wing.regions[0].tip_le: expected an array of 3 numbers");
    reject("\"root_le\": [0.5, 2, 0.1]", "\"root_le\": [0.5, \"2\", 0.1]", FV_ERR_INVALID,
           "wing.regions[1].root_le: expected an array of 3 numbers");
    reject("\"n_span\": 3", "\"n_span\": 3.5", FV_ERR_INVALID, "wing.regions[0].n_span: expected an integer");
    reject("\"n_span\": 3", "\"n_span\": \"3\"", FV_ERR_INVALID, "wing.regions[0].n_span: expected a number");
    reject("\"area\": 10", "\"area\": [10]", FV_ERR_INVALID, "reference.area: expected a number");
    reject("\"tip_correction\": false", "\"tip_correction\": 0", FV_ERR_INVALID, "solver.tip_correction: expected true or false");
    reject("\"name\": \"base\"", "\"name\": 3", FV_ERR_INVALID, "name: expected a string");
    reject("\"name\": \"base\"", "\"name\": \"\"", FV_ERR_INVALID, "name: must be a non-empty file-name-safe string");
    reject("\"name\": \"base\"", "\"name\": \"../x\"", FV_ERR_INVALID, "name: must be a non-empty file-name-safe string");
    reject("\"name\": \"base\"",
           "\"name\": \"xxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxxx\"",
           FV_ERR_LIMIT, "name: string longer than 127 characters");
    reject("\"description\": \"test case\"", "\"description\": null", FV_ERR_INVALID, "description: expected a string");
    reject("\"GJ\": [1e4, 2e4]", "\"GJ\": [1e4]", FV_ERR_INVALID, "structure.GJ: expected a number or an array of 2 numbers");
    reject("\"root_gap\": \"dummy\"", "\"root_gap\": true", FV_ERR_INVALID, "wing.root_gap: expected");
    reject(", \"elastic_axis\": {\"root\": [0.8, 0.5, 0], \"tip\": [1.1, 2, 0.1]}", ", \"elastic_axis\": [1]", FV_ERR_INVALID,
           "wing.regions[0].elastic_axis: expected an object");
    reject("\"reference\": {\"area\": 10, \"chord\": 1.25, \"span\": 8}", "\"reference\": 1", FV_ERR_INVALID,
           "reference: expected an object");

    /* Missing required keys. */
    reject("\"density\": 1.2, ", "", FV_ERR_INVALID, "flow.density: required key missing");
    reject("\"n_span\": 5, ", "", FV_ERR_INVALID, "wing.regions[1].n_span: required key missing");
    reject("\"n_chord\": 4, ", "", FV_ERR_INVALID, "wing.n_chord: required key missing");
    reject("\"area\": 10, ", "", FV_ERR_INVALID, "reference.area: required key missing");
    reject("\"EA\": 1e8, ", "", FV_ERR_INVALID, "structure.EA: required key missing");
    reject("\"model\": \"beam\", ", "", FV_ERR_INVALID, "structure.model: required key missing");
    reject("\"root\": [0.8, 0.5, 0], ", "", FV_ERR_INVALID, "wing.regions[0].elastic_axis.root: required key missing");

    /* Non-finite numbers (1e999 parses to inf). */
    reject("\"speed\": 30", "\"speed\": 1e999", FV_ERR_INVALID, "flow.speed: number must be finite");
    reject("\"tip_te\": [2, 4, 0.3]", "\"tip_te\": [2, -1e999, 0.3]", FV_ERR_INVALID, "wing.regions[1].tip_te[1]: number must be finite");
    reject("\"EA\": 1e8", "\"EA\": 1e999", FV_ERR_INVALID, "structure.EA: number must be finite");
    reject("\"GJ\": [1e4, 2e4]", "\"GJ\": [1e4, 2e999]", FV_ERR_INVALID, "structure.GJ[1]: number must be finite");
    reject("\"root_gap\": \"dummy\"", "\"root_gap\": 1e999", FV_ERR_INVALID, "wing.root_gap: number must be finite");

    /* Impossible geometry and ranges. */
    reject("\"root_te\": [2, 0.5, 0]", "\"root_te\": [0, 0.5, 0]", FV_ERR_GEOMETRY, "wing.regions[0].root_te: root chord must be positive");
    reject("\"tip_te\": [2, 4, 0.3]", "\"tip_te\": [0.5, 4, 0.3]", FV_ERR_GEOMETRY, "wing.regions[1].tip_te: tip chord must be positive");
    reject("\"tip_le\": [1, 4, 0.3]", "\"tip_le\": [1, 2, 0.1]", FV_ERR_GEOMETRY, "wing.regions[1].tip_le: span must be positive");
    reject("\"n_span\": 3", "\"n_span\": 0", FV_ERR_INVALID, "wing.regions[0].n_span: must be >= 1");
    reject("\"n_span\": 3", "\"n_span\": -2", FV_ERR_INVALID, "wing.regions[0].n_span: must be >= 1");
    reject("\"n_chord\": 4", "\"n_chord\": 0", FV_ERR_INVALID, "wing.n_chord: must be >= 1");
    reject("\"n_chord\": 4", "\"n_chord\": 5", FV_ERR_INVALID, "wing.n_chord: must be even with an elastic axis");
    reject("{\"root_le\": [0.5, 2, 0.1]", "{\"root_le\": [0.501, 2, 0.1]", FV_ERR_GEOMETRY,
           "wing.regions[1].root_le: region does not join");
    reject("\"root_te\": [2, 2, 0.1]", "\"root_te\": [2, 2, 0.1000001]", FV_ERR_GEOMETRY,
           "wing.regions[1].root_te: region does not join");
    reject("\"root\": [0.8, 0.5, 0]", "\"root\": [2.5, 0.5, 0]", FV_ERR_GEOMETRY, "wing.regions[0].elastic_axis.root: point must lie on the root chord");
    reject("\"tip\": [1.4, 4, 0.3]", "\"tip\": [1.4, 4, 0.5]", FV_ERR_GEOMETRY, "wing.regions[1].elastic_axis.tip: point must lie on the tip chord");
    reject("\"root\": [1.1, 2, 0.1]", "\"root\": [1.2, 2, 0.1]", FV_ERR_GEOMETRY, "wing.regions[1].elastic_axis.root: does not meet");
    reject(", \"elastic_axis\": {\"root\": [1.1, 2, 0.1], \"tip\": [1.4, 4, 0.3]}", "", FV_ERR_INVALID,
           "wing.regions[1].elastic_axis: give an elastic axis for every region or for none");
    reject("\"area\": 10", "\"area\": 0", FV_ERR_INVALID, "reference.area: must be a finite number > 0");
    reject("\"chord\": 1.25", "\"chord\": -1", FV_ERR_INVALID, "reference.chord: must be a finite number > 0");
    reject("\"span\": 8", "\"span\": 0", FV_ERR_INVALID, "reference.span: must be a finite number > 0");
    reject("\"speed\": 30", "\"speed\": 0", FV_ERR_INVALID, "flow.speed: must be a finite number > 0");
    reject("\"density\": 1.2", "\"density\": -1.2", FV_ERR_INVALID, "flow.density: must be a finite number > 0");
    reject("\"alpha_deg\": 3", "\"alpha_deg\": 90", FV_ERR_INVALID, "flow.alpha_deg: must lie in (-90, 90)");
    reject("\"cd0\": 0.01", "\"cd0\": -0.01", FV_ERR_INVALID, "flow.cd0: must be a finite number >= 0");
    reject("\"weight\": 500", "\"weight\": -1", FV_ERR_INVALID, "weight: must be a finite number >= 0");
    reject("\"geometry_tolerance\": 1e-9", "\"geometry_tolerance\": -1", FV_ERR_INVALID, "solver.geometry_tolerance: must be");
    reject("\"root_gap\": \"dummy\"", "\"root_gap\": 0.6", FV_ERR_GEOMETRY, "wing.regions[0].root_le: y = 0.5 lies left of the symmetry plane");
    reject("\"EI_flap\": 3e4", "\"EI_flap\": 0", FV_ERR_INVALID, "structure.EI_flap[0]: must be a finite number > 0");
    reject("\"mass_per_length\": [2, 1]", "\"mass_per_length\": [2, -1]", FV_ERR_INVALID, "structure.mass_per_length[1]: must be");
    reject("\"elements\": 12", "\"elements\": 0", FV_ERR_INVALID, "structure.elements: must be in");
    reject("\"axis_chord_fraction\": 0.4", "\"axis_chord_fraction\": 1.5", FV_ERR_INVALID, "structure.axis_chord_fraction: must lie in [0, 1]");
    reject("\"increments\": 3", "\"increments\": 0", FV_ERR_INVALID, "coupling.increments: must be in");
    reject("\"max_iterations\": 40", "\"max_iterations\": 1", FV_ERR_INVALID, "coupling.max_iterations: must be in");
    reject("\"tolerance\": 1e-7", "\"tolerance\": -1", FV_ERR_INVALID, "coupling.tolerance: must be a finite number >= 0");
    reject("\"tolerance\": 1e-7,\n   \"abs_tolerance\": 1e-9", "\"tolerance\": 0, \"abs_tolerance\": 0", FV_ERR_INVALID,
           "coupling.tolerance: tolerance and abs_tolerance cannot both be 0");
    reject("\"relaxation\": 0.3", "\"relaxation\": 2.5", FV_ERR_INVALID, "coupling.relaxation: must lie in (0, 2]");
    reject("\"relaxation\": 0.3", "\"relaxation\": 0", FV_ERR_INVALID, "coupling.relaxation: must lie in (0, 2]");
    reject("\"divergence_factor\": 50", "\"divergence_factor\": 1", FV_ERR_INVALID, "coupling.divergence_factor: must be");

    /* Bad enum strings. */
    reject("\"root_gap\": \"dummy\"", "\"root_gap\": \"fill\"", FV_ERR_INVALID, "wing.root_gap: unknown value \"fill\"");
    reject("\"span_spacing\": \"cosine\"", "\"span_spacing\": \"sine\"", FV_ERR_INVALID, "wing.span_spacing: unknown value");
    reject("\"loads\": \"kj\"", "\"loads\": \"KJ\"", FV_ERR_INVALID, "solver.loads: unknown value \"KJ\"");
    reject("\"model\": \"beam\"", "\"model\": \"shell\"", FV_ERR_INVALID, "structure.model: unknown value");
    reject("\"acceleration\": \"iqn-ils\"", "\"acceleration\": \"broyden\"", FV_ERR_INVALID, "coupling.acceleration: unknown value");

    /* Limits. */
    reject("\"n_span\": 5", "\"n_span\": 30000", FV_ERR_LIMIT, "wing.regions[1].n_span: the mesh would have more than 100000 panels");
    reject("\"n_span\": 5", "\"n_span\": 1e12", FV_ERR_LIMIT, "wing.regions[1].n_span: 1e+12 is too large");
    reject("\"n_chord\": 4", "\"n_chord\": 200000", FV_ERR_LIMIT, "wing.n_chord");

    /* Malformed JSON and a top level that is not an object. */
    reject("\"weight\": 500,", "\"weight\": 500,,", FV_ERR_PARSE, "malformed JSON at line 11");
    reject("}\n", "} trailing\n", FV_ERR_PARSE, "malformed JSON");
}

static void test_not_object(void)
{
    fv_case c;
    fv_error e;
    FVT_CHECK(fv_case_parse_json("{\"wing\": {\"regions\": [], \"n_chord\": 2}}", &c, &e) == FV_ERR_INVALID &&
              strstr(e.msg, "wing.regions: expected a non-empty array"));
    FVT_CHECK(fv_case_parse_json("{\"wing\": 3}", &c, &e) == FV_ERR_INVALID && strstr(e.msg, "wing: expected an object"));
    FVT_CHECK(fv_case_parse_json("[1, 2]", &c, &e) == FV_ERR_INVALID && strstr(e.msg, "top level"));
    FVT_CHECK(fv_case_parse_json("{}", &c, &e) == FV_ERR_INVALID && strstr(e.msg, "wing: required key missing"));
}

static void test_examples(void)
{
    static const char *names[] = { "garner", "saunders_00", "saunders_15", "saunders_30", "saunders_45",
                                   "ae249_4x10", "ae249_6x20", "cranked" };
    static const int panels[] = { 200, 200, 200, 200, 200, 40, 120, 280 };
    for (size_t k = 0; k < sizeof names / sizeof *names; k++) {
        char rel[128], path[1024];
        snprintf(rel, sizeof rel, "examples/%s.json", names[k]);
        fvt_source_path(rel, path, sizeof path);
        fv_case c;
        fv_error e;
        int rc = fv_case_load_file(path, &c, &e);
        fvt_check_(rc == FV_OK, __FILE__, __LINE__, names[k]);
        if (rc) {
            fprintf(stderr, "  %s\n", e.msg);
            continue;
        }
        FVT_CHECK(strcmp(c.name, names[k]) == 0);
        fv_mesh m;
        FVT_CHECK(fv_mesh_build(&c, &m, &e) == FV_OK);
        fvt_check_(m.n_panels == panels[k], __FILE__, __LINE__, names[k]);
        fv_mesh_free(&m);
        fv_case_free(&c);
    }
    fv_case c;
    fv_error e;
    FVT_CHECK(fv_case_load_file("/nonexistent/x.json", &c, &e) == FV_ERR_IO && strstr(e.msg, "/nonexistent/x.json"));
}

/* The mass model: inertias per section, point masses and point loads. */
static void test_mass_model(void)
{
    const char *G = "\"gravity\": 9.81}";
    char *t = mutate(G, "\"gravity\": 9.81, \"torsional_inertia\": [0.2, 0.1], \"flap_rotary_inertia\": 0.01,"
                        " \"point_masses\": [{\"position\": [1, 4, 0.3], \"mass\": 0.5, \"inertia\": [1e-3, 2e-3, 3e-3]},"
                        " {\"position\": [0.9, 2, 0], \"mass\": 2}],"
                        " \"point_loads\": [{\"position\": [1.2, 3, 0.2], \"force\": [0, 0, -10]}]}");
    fv_case c, d;
    fv_error e;
    int rc = fv_case_parse_json(t, &c, &e);
    FVT_CHECK(rc == FV_OK);
    if (rc) {
        fprintf(stderr, "  %s\n", e.msg);
        free(t);
        return;
    }
    FVT_NEAR(c.structure.sections[0].torsional_inertia, 0.2, 0);
    FVT_NEAR(c.structure.sections[1].torsional_inertia, 0.1, 0);
    FVT_NEAR(c.structure.sections[1].flap_rotary_inertia, 0.01, 0);
    FVT_NEAR(c.structure.sections[1].chord_rotary_inertia, 0, 0);
    FVT_CHECK(c.structure.n_point_masses == 2 && c.structure.n_point_loads == 1);
    FVT_NEAR(c.structure.point_masses[0].inertia[2], 3e-3, 0);
    FVT_NEAR(c.structure.point_masses[1].mass, 2, 0);
    FVT_NEAR(c.structure.point_masses[1].inertia[0], 0, 0);
    FVT_NEAR(c.structure.point_loads[0].force[2], -10, 0);
    FVT_CHECK(fv_case_copy(&d, &c, &e) == FV_OK);
    FVT_CHECK(d.structure.point_masses != c.structure.point_masses && d.structure.point_loads != c.structure.point_loads);
    FVT_NEAR(d.structure.point_masses[0].position[1], 4, 0);
    fv_case_free(&d);
    fv_case_free(&c);
    free(t);

    reject(G, "\"gravity\": 9.81, \"torsional_inertia\": -1}", FV_ERR_INVALID, "structure.torsional_inertia[0]: must be");
    reject(G, "\"gravity\": 9.81, \"torsional_inertia\": 0.001}", FV_ERR_INVALID,
           "structure.torsional_inertia[0]: 0.001 kg m is less than mass_per_length * mass_offset^2");
    reject(G, "\"gravity\": 9.81, \"chord_rotary_inertia\": [0, -2]}", FV_ERR_INVALID, "structure.chord_rotary_inertia[1]");
    reject(G, "\"gravity\": 9.81, \"point_masses\": [{\"position\": [1, 4, 0.3], \"mass\": -0.5}]}", FV_ERR_INVALID,
           "structure.point_masses[0].mass: must be");
    reject(G, "\"gravity\": 9.81, \"point_masses\": [{\"position\": [1, 4, 0.3], \"mass\": 1, \"inertia\": [0, -1, 0]}]}",
           FV_ERR_INVALID, "structure.point_masses[0].inertia");
    reject(G, "\"gravity\": 9.81, \"point_masses\": [{\"mass\": 1}]}", FV_ERR_INVALID,
           "structure.point_masses[0].position: required key missing");
    reject(G, "\"gravity\": 9.81, \"point_masses\": [{\"position\": [1, 4, 0.3], \"mass\": 1, \"Ixx\": 1}]}", FV_ERR_INVALID,
           "structure.point_masses[0].Ixx: unknown key");
    reject(G, "\"gravity\": 9.81, \"point_masses\": {\"mass\": 1}}", FV_ERR_INVALID, "structure.point_masses: expected an array");
    reject(G, "\"gravity\": 9.81, \"point_masses\": [3]}", FV_ERR_INVALID, "structure.point_masses[0]: expected an object");
    reject(G, "\"gravity\": 9.81, \"point_loads\": [{\"position\": [1, 4, 0.3], \"force\": [0, 1e999, 0]}]}", FV_ERR_INVALID,
           "structure.point_loads[0].force[1]: number must be finite");
    reject(G, "\"gravity\": 9.81, \"point_loads\": [{\"position\": [1, 4, 0.3]}]}", FV_ERR_INVALID,
           "structure.point_loads[0].force: required key missing");
}

int main(void)
{
    test_base();
    test_mass_model();
    test_defaults();
    test_rejections();
    test_not_object();
    test_examples();
    return fvt_finish("test_case_json");
}

#include "json.h"

#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *p;
    const char *path;
} parser_t;

static void fail(const parser_t *ps, const char *what)
{
    fprintf(stderr, "%s: JSON error near \"%.20s\": %s\n", ps->path, ps->p, what);
    exit(2);
}

static void skip_ws(parser_t *ps)
{
    while (*ps->p == ' ' || *ps->p == '\n' || *ps->p == '\r' || *ps->p == '\t')
        ps->p++;
}

static json_t *node(json_kind_t kind)
{
    json_t *v = calloc(1, sizeof *v);
    v->kind = kind;
    return v;
}

/* Strings in the vectors are ASCII; escapes other than \uXXXX are enough. */
static char *parse_string(parser_t *ps)
{
    if (*ps->p != '"')
        fail(ps, "expected string");
    ps->p++;
    size_t cap = 16, n = 0;
    char *s = malloc(cap);
    while (*ps->p != '"') {
        char c = *ps->p++;
        if (c == '\0')
            fail(ps, "unterminated string");
        if (c == '\\') {
            c = *ps->p++;
            switch (c) {
            case 'n': c = '\n'; break;
            case 't': c = '\t'; break;
            case 'r': c = '\r'; break;
            case 'b': c = '\b'; break;
            case 'f': c = '\f'; break;
            case '"': case '\\': case '/': break;
            default: fail(ps, "unsupported escape");
            }
        }
        if (n + 2 > cap)
            s = realloc(s, cap *= 2);
        s[n++] = c;
    }
    ps->p++;
    s[n] = '\0';
    return s;
}

static json_t *parse_value(parser_t *ps);

static void append(json_t *v, char *key, json_t *item)
{
    v->items = realloc(v->items, (size_t)(v->count + 1) * sizeof *v->items);
    v->keys = realloc(v->keys, (size_t)(v->count + 1) * sizeof *v->keys);
    v->items[v->count] = item;
    v->keys[v->count] = key;
    v->count++;
}

static json_t *parse_container(parser_t *ps, bool object)
{
    json_t *v = node(object ? JSON_OBJECT : JSON_ARRAY);
    const char close = object ? '}' : ']';
    ps->p++;
    skip_ws(ps);
    if (*ps->p == close) {
        ps->p++;
        return v;
    }
    for (;;) {
        char *key = NULL;
        skip_ws(ps);
        if (object) {
            key = parse_string(ps);
            skip_ws(ps);
            if (*ps->p++ != ':')
                fail(ps, "expected ':'");
        }
        append(v, key, parse_value(ps));
        skip_ws(ps);
        if (*ps->p == ',') {
            ps->p++;
            continue;
        }
        if (*ps->p++ != close)
            fail(ps, "expected ',' or end of container");
        return v;
    }
}

static json_t *parse_value(parser_t *ps)
{
    skip_ws(ps);
    const char c = *ps->p;
    if (c == '{' || c == '[')
        return parse_container(ps, c == '{');
    if (c == '"') {
        json_t *v = node(JSON_STRING);
        v->string = parse_string(ps);
        return v;
    }
    static const struct { const char *word; json_kind_t kind; double value; } words[] = {
        {"true", JSON_BOOL, 1}, {"false", JSON_BOOL, 0}, {"null", JSON_NULL, 0}};
    for (size_t i = 0; i < sizeof words / sizeof words[0]; i++) {
        const size_t n = strlen(words[i].word);
        if (strncmp(ps->p, words[i].word, n) == 0) {
            ps->p += n;
            json_t *v = node(words[i].kind);
            v->number = words[i].value;
            return v;
        }
    }
    char *end;
    const double d = strtod(ps->p, &end);
    if (end == ps->p)
        fail(ps, "unexpected character");
    ps->p = end;
    json_t *v = node(JSON_NUMBER);
    v->number = d;
    return v;
}

json_t *json_load(const char *path)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        perror(path);
        exit(2);
    }
    fseek(f, 0, SEEK_END);
    const long size = ftell(f);
    fseek(f, 0, SEEK_SET);
    char *text = malloc((size_t)size + 1);
    if (fread(text, 1, (size_t)size, f) != (size_t)size) {
        perror(path);
        exit(2);
    }
    text[size] = '\0';
    fclose(f);
    parser_t ps = {text, path};
    json_t *v = parse_value(&ps);
    skip_ws(&ps);
    if (*ps.p != '\0')
        fail(&ps, "trailing characters");
    free(text);
    return v;
}

void json_free(json_t *v)
{
    for (int i = 0; i < v->count; i++) {
        json_free(v->items[i]);
        free(v->keys[i]);
    }
    free(v->items);
    free(v->keys);
    free(v->string);
    free(v);
}

const json_t *json_get(const json_t *object, const char *key)
{
    if (!object || object->kind != JSON_OBJECT)
        return NULL;
    for (int i = 0; i < object->count; i++)
        if (strcmp(object->keys[i], key) == 0)
            return object->items[i];
    return NULL;
}

const json_t *json_at(const json_t *array, int i)
{
    if (!array || array->kind != JSON_ARRAY || i < 0 || i >= array->count) {
        fprintf(stderr, "json_at: index %d out of range\n", i);
        exit(2);
    }
    return array->items[i];
}

int json_count(const json_t *v) { return v ? v->count : 0; }

double json_num(const json_t *v)
{
    if (!v || (v->kind != JSON_NUMBER && v->kind != JSON_BOOL)) {
        fprintf(stderr, "json_num: not a number\n");
        exit(2);
    }
    return v->number;
}

const char *json_str(const json_t *v)
{
    if (!v || v->kind != JSON_STRING) {
        fprintf(stderr, "json_str: not a string\n");
        exit(2);
    }
    return v->string;
}

size_t json_hex(const json_t *v, uint8_t *buf, size_t cap)
{
    const char *s = json_str(v);
    const size_t n = strlen(s) / 2;
    if (n > cap || strlen(s) % 2) {
        fprintf(stderr, "json_hex: bad or too long hex string\n");
        exit(2);
    }
    for (size_t i = 0; i < n; i++) {
        unsigned byte;
        if (sscanf(s + 2 * i, "%2x", &byte) != 1) {
            fprintf(stderr, "json_hex: bad hex\n");
            exit(2);
        }
        buf[i] = (uint8_t)byte;
    }
    return n;
}

static int flatten(const json_t *v, float *out, int at, int n)
{
    if (v->kind == JSON_ARRAY) {
        for (int i = 0; i < v->count; i++)
            at = flatten(v->items[i], out, at, n);
        return at;
    }
    if (at >= n) {
        fprintf(stderr, "json_floats: more than %d numbers\n", n);
        exit(2);
    }
    out[at] = (float)json_num(v);
    return at + 1;
}

void json_floats(const json_t *v, float *out, int n)
{
    if (flatten(v, out, 0, n) != n) {
        fprintf(stderr, "json_floats: fewer than %d numbers\n", n);
        exit(2);
    }
}

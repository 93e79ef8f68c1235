/* A small JSON reader for the test vectors (tests only: uses malloc and stdio). */
#ifndef SPIDAR_JSON_H
#define SPIDAR_JSON_H

#include <stddef.h>
#include <stdint.h>

typedef enum { JSON_NULL, JSON_BOOL, JSON_NUMBER, JSON_STRING, JSON_ARRAY, JSON_OBJECT } json_kind_t;

typedef struct json json_t;
struct json {
    json_kind_t kind;
    double number; /* also 0/1 for booleans */
    char *string;
    int count;      /* array or object members */
    json_t **items;
    char **keys;    /* object keys, parallel to items */
};

/* Parses a whole file; prints the error and exits on failure. */
json_t *json_load(const char *path);
void json_free(json_t *v);

const json_t *json_get(const json_t *object, const char *key); /* NULL if absent */
const json_t *json_at(const json_t *array, int i);
int json_count(const json_t *v);
double json_num(const json_t *v);
const char *json_str(const json_t *v);
/* Decodes a hex string member into buf; returns the byte count (exits if > cap). */
size_t json_hex(const json_t *v, uint8_t *buf, size_t cap);
/* Reads an array of n numbers (nested arrays are flattened in order). */
void json_floats(const json_t *v, float *out, int n);

#endif

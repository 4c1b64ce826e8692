/* api_json_write.c - a cJSON tree written back as compact JSON, every number exactly as parsed. */
#include "api_json.h"

#include <string.h>

void api_json_write(api_buf *b, const cJSON *node) {
    if (cJSON_IsNumber(node)) {
        api_buf_number(b, node->valuedouble);
    } else if (cJSON_IsString(node)) {
        api_buf_string(b, node->valuestring, strlen(node->valuestring));
    } else if (cJSON_IsTrue(node)) {
        api_buf_puts(b, "true");
    } else if (cJSON_IsFalse(node)) {
        api_buf_puts(b, "false");
    } else if (cJSON_IsArray(node) || cJSON_IsObject(node)) {
        bool object = cJSON_IsObject(node);
        api_buf_putc(b, object ? '{' : '[');
        const cJSON *c;
        cJSON_ArrayForEach(c, node) {
            if (c != node->child) {
                api_buf_putc(b, ',');
            }
            if (object) {
                api_buf_string(b, c->string ? c->string : "", c->string ? strlen(c->string) : 0);
                api_buf_putc(b, ':');
            }
            api_json_write(b, c);
        }
        api_buf_putc(b, object ? '}' : ']');
    } else {
        api_buf_puts(b, "null");
    }
}

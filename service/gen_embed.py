#!/usr/bin/env python3
"""gen_embed.py - writes a C file holding api/openapi.yaml as svc_openapi_yaml[], for /openapi.yaml."""
import sys


def main():
    data = open(sys.argv[1], "rb").read()
    out = ["/* generated from api/openapi.yaml by service/gen_embed.py; do not edit */",
           '#include "../../service/svc.h"', "",
           "const char svc_openapi_yaml[] = {"]
    for i in range(0, len(data), 16):
        out.append("    " + ", ".join("%d" % b for b in data[i:i + 16]) + ",")
    out += ["    0};", "const size_t svc_openapi_yaml_len = %d;" % len(data), ""]
    sys.stdout.write("\n".join(out))


if __name__ == "__main__":
    main()

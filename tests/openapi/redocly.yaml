# redocly.yaml - lint rules for api/openapi.yaml: the recommended set, errors fail the build.
extends:
  - recommended
rules:
  no-unused-components: error
  info-license: error

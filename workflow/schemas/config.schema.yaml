$schema: "https://json-schema.org/draft/2020-12/schema"
description: configuration of the isph workflow
type: object
additionalProperties: false
required: [cases, sweeps]
properties:
  cases:
    description: run name -> scene file, or -> {scene, overrides, alone}; overrides are --set values of
      the case and its sweep points, alone those of the case's own run only
    type: object
    minProperties: 1
    additionalProperties:
      oneOf:
        - {type: string, pattern: "\\.toml$"}
        - type: object
          additionalProperties: false
          required: [scene]
          properties:
            scene: {type: string, pattern: "\\.toml$"}
            overrides: {type: array, items: {type: string, pattern: "^[a-z_]+\\.[a-z0-9_]+=.+$"}}
            alone: {type: array, items: {type: string, pattern: "^[a-z_]+\\.[a-z0-9_]+=.+$"}}
  overrides:
    description: section.key=value given to every run
    type: array
    items: {type: string, pattern: "^[a-z_]+\\.[a-z0-9_]+=.+$"}
    default: []
  sweeps:
    type: object
    additionalProperties:
      type: object
      additionalProperties: false
      required: [cases, key, values]
      properties:
        cases: {type: array, items: {type: string}, minItems: 1}
        key: {type: string, pattern: "^[a-z_]+\\.[a-z0-9_]+$"}
        values: {type: array, minItems: 1}
        overrides: {type: array, items: {type: string}}
        proportional:
          description: section.key -> factor; each point sets the key to factor × its value
          type: object
          propertyNames: {pattern: "^[a-z_]+\\.[a-z0-9_]+$"}
          additionalProperties: {type: number, exclusiveMinimum: 0}

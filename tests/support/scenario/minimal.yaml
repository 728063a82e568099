# The smallest scenario: everything not given takes its default (docs/input-reference.md).
platelets:
  count: 50

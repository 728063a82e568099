scenario: {name: "\x00\u00e9\t:#"}
platelets: {count: 1e400}
box: {seed: 18446744073709551616}

# BOM, CRLF line ends and an escaped control character.
rig: "café \u0007"
channels: []
hal: {backend: sim}

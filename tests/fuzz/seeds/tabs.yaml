# Tabs where YAML forbids them (indentation) and allows them (inside flow values).
channels:
	- reference: {type:	sine, amplitude: 1}
hal:
  backend:	sim

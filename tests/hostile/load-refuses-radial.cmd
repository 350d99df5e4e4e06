# expect: 1 network.layout: a radial layout
load designs/radial-cone.yaml -p 50kPa --force 1N

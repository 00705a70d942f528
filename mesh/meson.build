# Mesh generators and section properties.
gdr_sources += files(
  'box_girder.c',
  'box_mesh.c',
  'box_params.c',
  'box_stations.c',
  'quadratic.c',
  'section_props.c',
)

# rockfrac_render: offscreen GL (OSMesa), shaders, PNG, image diff. Never includes engine/.

name: x
max_kernel_args: -5
max_parameter_size: 99999999999999999999
packing: sometimes
fp64: maybe
build_options: {a: b}
name: dup

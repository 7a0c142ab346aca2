// placeholder until crate lands

//! Prints the paper's fuzzy controller as a MATLAB `.fis` file:
//! `cargo run -p kangaroo-control --example write_paper_fis > data/fis/kangaroo_paper.fis`.

fn main() {
    print!("{}", kangaroo_control::paper_fis());
}

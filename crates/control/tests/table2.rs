//! Table 2 (the fuzzy rule table) against an independent transcription in the printed layout.

use kangaroo_control::{Linguistic, TABLE2, paper_fis, paper_spec};

/// Table 2 as it appears in the paper's text: a header row of EC values, then seven groups of
/// three rows (F_p1, F_p2, F_p3) for E = NB … PB; a group label stands at the start of one row.
const PRINTED: &str = "
	EC
		NB	NM	NS	ZE	PS	PM	PB
		PM	PM	PM	PS	PS	ZE	ZE
	NB	PB	PB	PM	PS	ZE	ZE	ZE
		PB	PB	PB	PM	PM	PS	ZE
		PM	PM	PS	PS	ZE	ZE	ZE
	NM	PB	PM	PM	PM	PS	ZE	ZE
		PB	PB	PM	PM	PS	ZE	ZE
	NS	PS	PS	PS	ZE	ZE	ZE	ZE
		PS	PS	PS	ZE	ZE	ZE	NS
		PB	PM	PM	PS	PS	ZE	ZE
E	ZE	PS	PS	ZE	ZE	ZE	ZE	ZE
		PS	PS	ZE	ZE	NS	NS	NM
		PB	PM	PS	ZE	NS	NM	NB
	PS	NM	NS	ZE	ZE	ZE	ZE	NS
		PS	ZE	ZE	NS	NS	NM	NM
		ZE	ZE	ZE	NS	NM	NM	NB
		NS	ZE	ZE	ZE	NS	NS	NM
	PM	ZE	ZE	NS	NM	NM	NM	NB
		ZE	ZE	NS	NM	NM	NB	NB
		ZE	ZE	NS	NS	NS	NM	NM
	PB	ZE	NS	NM	NM	NM	NB	NB
		ZE	NS	NM	NM	NB	NB	NB
";

/// Parses [`PRINTED`] into `[E][output][EC]`, checking the header and the group labels.
fn parse_printed() -> [[[Linguistic; 7]; 3]; 7] {
    let mut rows: Vec<(Option<Linguistic>, Vec<Linguistic>)> = Vec::new();
    for line in PRINTED.lines() {
        let labels: Vec<Linguistic> = line
            .split_whitespace()
            .filter_map(Linguistic::from_label)
            .collect();
        match labels.len() {
            0 => {}
            7 => rows.push((None, labels)),
            8 => rows.push((Some(labels[0]), labels[1..].to_vec())),
            n => panic!("row with {n} labels: {line}"),
        }
    }
    let (header, body) = rows.split_first().unwrap();
    assert_eq!(header.1, Linguistic::ALL.to_vec(), "EC header");
    assert_eq!(body.len(), 21);
    let mut t = [[[Linguistic::ZE; 7]; 3]; 7];
    for (r, (label, cells)) in body.iter().enumerate() {
        let (e, out) = (r / 3, r % 3);
        if let Some(l) = label {
            assert_eq!(*l, Linguistic::ALL[e], "group label on row {}", r + 1);
        }
        t[e][out].copy_from_slice(cells);
    }
    t
}

#[test]
fn every_consequent_matches_the_printed_table() {
    let printed = parse_printed();
    let mut checked = 0;
    for e in 0..7 {
        for out in 0..3 {
            for ec in 0..7 {
                assert_eq!(
                    TABLE2[e][out][ec],
                    printed[e][out][ec],
                    "E = {:?}, F_p{}, EC = {:?}",
                    Linguistic::ALL[e],
                    out + 1,
                    Linguistic::ALL[ec]
                );
                checked += 1;
            }
        }
    }
    assert_eq!(checked, 147);
}

#[test]
fn paper_rules_carry_the_table() {
    let spec = paper_spec(101).unwrap();
    assert_eq!(spec.rules.len(), 49);
    let printed = parse_printed();
    for r in &spec.rules {
        let (e, ec) = (r.antecedents[0] as usize - 1, r.antecedents[1] as usize - 1);
        for (out, &c) in r.consequents.iter().enumerate() {
            assert_eq!(c, printed[e][out][ec].fis_index());
        }
    }
    let fis = paper_fis();
    // E = NB, EC = NB: PM, PB, PB.
    assert!(fis.contains("\n1 1, 6 7 7 (1) : 1\n"), "{fis}");
}

//! Bytes → a list of simplices (length 1..=5, vertices 0..31) → the complex builder and Betti
//! numbers: errors for bad simplices, otherwise χ = Σ(−1)ᵏβₖ = Σ(−1)ᵏfₖ.
#![no_main]
use decflow_dec::SimplicialComplex;
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let mut simplices = Vec::new();
    let mut i = 0;
    while i < data.len() && simplices.len() < 64 {
        let len = (data[i] % 5) as usize + 1;
        let verts: Vec<u32> = data[i + 1..(i + 1 + len).min(data.len())].iter().map(|b| (b % 32) as u32).collect();
        i += 1 + len;
        simplices.push(verts);
    }
    let Ok(cx) = SimplicialComplex::new(&simplices) else { return };
    let f = cx.f_vector();
    let b = cx.betti_numbers();
    let alt = |v: &[usize]| v.iter().enumerate().map(|(k, &x)| if k % 2 == 0 { x as i64 } else { -(x as i64) }).sum::<i64>();
    assert_eq!(alt(&f), alt(&b));
    assert_eq!(alt(&f), cx.euler_characteristic());
});

//! Building blocks of post-processing on signals with known answers: the spectrogram of a pure
//! tone, the envelope of a constant-amplitude sine, and reading a run's `timeseries.csv`.

use whirl_sim::post::merit::envelope_amplitude;
use whirl_sim::post::{Recording, Spectrogram, StftOptions, column};

/// Samples at `fs` Hz over `duration` s.
fn times(fs: f64, duration: f64) -> Vec<f64> {
    let n = (duration * fs).round() as usize + 1;
    (0..n).map(|i| i as f64 / fs).collect()
}

#[test]
fn pure_tone_peaks_at_its_normalised_frequency() {
    let (fs, duration) = (1000.0, 8.0);
    let max_speed_rpm = 6000.0; // 100 rev/s
    let (tone_hz, amplitude) = (37.0, 2.5e-6);
    let t = times(fs, duration);
    let speed = vec![max_speed_rpm; t.len()];
    // A static offset, as the journal's equilibrium position: must not show up as a peak.
    let x: Vec<f64> = t
        .iter()
        .map(|&t| -4e-6 + amplitude * (std::f64::consts::TAU * tone_hz * t + 0.3).sin())
        .collect();
    let spec =
        Spectrogram::compute(&t, &speed, &x, max_speed_rpm, &StftOptions::default()).unwrap();
    // About 200 frames by default (integer division of the hop can add a few).
    assert!(
        (195..=215).contains(&spec.n_frames()),
        "{}",
        spec.n_frames()
    );
    let f_tone = tone_hz / (max_speed_rpm / 60.0);
    // The parabola through the highest bin and its neighbours places the peak within half a
    // bin of the (padded) frequency grid.
    let tol_f = 0.5 * spec.f[1];
    // Hann scalloping at 1/8 bin off (4x zero padding) is 1.0 % before the parabolic
    // refinement of the peak.
    const RTOL_TONE_AMPLITUDE: f64 = 0.01;
    for i in 0..spec.n_frames() {
        assert!((spec.f_rot[i] - 1.0).abs() < 1e-12);
        let (f, a) = spec.peak_in(i, 0.0, *spec.f.last().unwrap()).unwrap();
        assert!(
            (f - f_tone).abs() <= tol_f,
            "frame {i}: peak at f = {f}, tone {f_tone}"
        );
        assert!(
            (a - amplitude).abs() <= RTOL_TONE_AMPLITUDE * amplitude,
            "frame {i}: amplitude {a}, tone {amplitude}"
        );
    }
    // The bin grid reaches the requested f_max and no further.
    let last = *spec.f.last().unwrap();
    assert!(
        last <= StftOptions::default().f_max && last > StftOptions::default().f_max - spec.f[1]
    );
}

#[test]
fn envelope_of_a_constant_amplitude_sine_is_its_amplitude() {
    let (fs, f_hz, amplitude) = (1000.0, 47.3, 3.0e-6);
    let t = times(fs, 4.0);
    let x: Vec<f64> = t
        .iter()
        .map(|&t| 7e-6 + amplitude * (std::f64::consts::TAU * f_hz * t).sin())
        .collect();
    // The highest sample of a period can miss the crest by half a sample: cos(pi f / fs).
    let tol = amplitude * (1.0 - (std::f64::consts::PI * f_hz / fs).cos());
    let starts: Vec<usize> = (0..x.len() - 200).step_by(97).collect();
    for (i, s) in envelope_amplitude(&x, &starts, 200).into_iter().enumerate() {
        assert!(
            s <= amplitude * (1.0 + 1e-12) && s >= amplitude - tol,
            "frame {i}: {s}"
        );
    }
    // The same through the spectrogram's frames.
    let speed = vec![3000.0; t.len()];
    let spec = Spectrogram::compute(&t, &speed, &x, 3000.0, &StftOptions::default()).unwrap();
    let env = envelope_amplitude(&x, &spec.frame_start, spec.window);
    assert_eq!(env.len(), spec.n_frames());
    assert!(env.iter().all(|s| (s - amplitude).abs() <= tol), "{env:?}");
}

#[test]
fn recording_reads_named_columns_and_tolerates_extras_and_a_cut_last_row() {
    let csv = "time_s, speed_rpm,x_seal_m,y_seal_m,eps_tsi,temperature_K\n\
               0.0,0,1e-6,2e-6,0.5,300\n\
               0.001,10,1.5e-6,2e-6,0.5,300\n\
               0.002,20,2e-6,2e-6,0.6,301\n\
               0.003,30,2e";
    let rec = Recording::from_csv_reader(csv.as_bytes(), "test.csv").unwrap();
    assert_eq!(rec.len(), 3, "the cut last row is dropped");
    assert_eq!(rec.time(), &[0.0, 0.001, 0.002]);
    assert_eq!(rec.speed_rpm(), &[0.0, 10.0, 20.0]);
    assert_eq!(
        rec.column(&column::x("seal")).unwrap(),
        &[1e-6, 1.5e-6, 2e-6]
    );
    assert_eq!(rec.column("temperature_K").unwrap()[2], 301.0);
    assert_eq!(rec.nodes(), vec!["seal".to_string()]);
    assert_eq!(rec.films(), vec!["tsi".to_string()]);
    assert!((rec.sample_rate() - 1000.0).abs() < 1e-9);
    let err = rec.column("x_disk_m").unwrap_err().to_string();
    assert!(
        err.contains("x_disk_m") && err.contains("x_seal_m"),
        "{err}"
    );

    // Malformed data names the line and column.
    let bad = "time_s,speed_rpm\n0,0\n0.1,abc\n0.2,3\n";
    let err = Recording::from_csv_reader(bad.as_bytes(), "bad.csv")
        .unwrap_err()
        .to_string();
    assert!(err.contains("speed_rpm") && err.contains("abc"), "{err}");
    // A short row that is not the last is an error.
    let bad = "time_s,speed_rpm\n0,0\n0.1\n0.2,3\n";
    assert!(Recording::from_csv_reader(bad.as_bytes(), "bad.csv").is_err());
    // Non-uniform sampling (raw integrator steps) is refused.
    let bad = "time_s,speed_rpm\n0,0\n0.1,1\n0.15,2\n0.3,3\n";
    let err = Recording::from_csv_reader(bad.as_bytes(), "bad.csv")
        .unwrap_err()
        .to_string();
    assert!(err.contains("uniformly"), "{err}");
    // time_s and speed_rpm are required.
    let bad = "time_s,x_seal_m\n0,0\n0.1,1\n";
    assert!(Recording::from_csv_reader(bad.as_bytes(), "bad.csv").is_err());
}

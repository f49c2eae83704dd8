"""Amplitude spectrum: sines on and between bins, peak selection, the mean, bad input."""

import math

import numpy as np
import pytest

from dynamics.spectrum import amplitude_spectrum

RATE = 1000.0
TIME = np.arange(2000) / RATE  # 2 s: bins of 0.5 Hz


def sine(amplitude, frequency, phase=0.0):
    return amplitude * np.cos(2 * math.pi * frequency * TIME + phase)


@pytest.mark.parametrize("window", ["hann", "boxcar"])
def test_sine_on_a_bin_shows_its_amplitude_in_that_bin(window):
    s = amplitude_spectrum(sine(3.7, 100.0, 0.4), RATE, window=window)
    np.testing.assert_allclose(s.frequency[:3], [0.0, 0.5, 1.0])
    assert s.frequency[-1] == RATE / 2 and s.amplitude.size == TIME.size // 2 + 1
    assert s.amplitude[200] == pytest.approx(3.7, rel=1e-12)
    # between bins the boxcar's slow side lobes (the negative-frequency image) bias the DTFT
    tolerance = {"hann": 1e-7, "boxcar": 1e-3}[window]
    assert s.peak_frequency.tolist() == pytest.approx([100.0], abs=tolerance)
    assert s.peak_amplitude.tolist() == pytest.approx([3.7], rel=tolerance)


@pytest.mark.parametrize("frequency", [100.25, 123.37, 61.1])
def test_hann_peak_between_bins_recovers_frequency_and_amplitude(frequency):
    s = amplitude_spectrum(sine(3.7, frequency, 1.3), RATE)
    # the plain bins read low between bins (Hann scalloping, up to 15 %) ...
    assert s.amplitude.max() < 3.7 * (1 - 1e-3) or abs(frequency * 2 - round(frequency * 2)) < 1e-9
    # ... the refined peak does not
    assert s.peak_frequency[0] == pytest.approx(frequency, abs=1e-6)
    assert s.peak_amplitude[0] == pytest.approx(3.7, rel=1e-6)


def test_boxcar_peak_between_bins_within_its_leakage():
    # the boxcar's side lobes fall as 1/offset: the negative-frequency image at 2 x 123.37 Hz
    # (about 490 bins away) biases the peak by about 1/(pi 490) = 6e-4 relative
    s = amplitude_spectrum(sine(3.7, 123.37, 0.2), RATE, window="boxcar")
    assert s.peak_frequency[0] == pytest.approx(123.37, abs=2e-3)
    assert s.peak_amplitude[0] == pytest.approx(3.7, rel=2e-3)


def test_two_tones_and_a_mean_largest_first():
    signal = 500.0 + sine(1.2, 271.1) + sine(3.7, 61.3, 0.5)
    s = amplitude_spectrum(signal, RATE, peaks=5)
    assert s.peak_frequency == pytest.approx([61.3, 271.1], abs=1e-6)  # side lobes rejected
    assert s.peak_amplitude == pytest.approx([3.7, 1.2], rel=1e-6)
    # the sample mean also holds the tones' incomplete periods (~ 3.7 / (2 pi 61.3 2 s) = 5e-3)
    assert s.amplitude[0] < 1e-2
    kept = amplitude_spectrum(signal, RATE, remove_mean=False, peaks=1)
    assert kept.amplitude[0] == pytest.approx(500.0, rel=1e-3)
    # the kept mean's Hann side lobe (1e-7 of 500 at 122 bins) pulls the peak by ~1e-5 Hz
    assert kept.peak_frequency == pytest.approx([61.3], abs=1e-4)


def test_prominence_threshold_drops_a_small_tone():
    # the prominence rule is off by default now (peaks above the local noise floor instead):
    # asked for, the earlier 5 % rule still drops the small tone
    signal = sine(1.0, 100.0) + sine(0.02, 300.0)
    assert amplitude_spectrum(signal, RATE, prominence=0.05).peak_frequency.size == 1
    assert amplitude_spectrum(signal, RATE, prominence=0.01).peak_frequency.size == 2


def test_constant_signal_has_no_peaks():
    s = amplitude_spectrum(np.full(64, 3.0), RATE)
    assert s.peak_frequency.size == 0 and s.peak_amplitude.size == 0
    assert np.abs(s.amplitude).max() == 0.0


@pytest.mark.parametrize(
    ("kwargs", "message"),
    [
        ({"signal": np.ones(3)}, "at least 4 samples"),
        ({"signal": np.ones((5, 2))}, "1-D"),
        ({"signal": np.array([1.0, 2.0, math.nan, 0.0, 1.0])}, "signal must be finite"),
        ({"sample_rate": 0.0}, "sample_rate must be positive"),
        ({"sample_rate": math.nan}, "sample_rate must be finite"),
        ({"window": "hamming"}, "window must be one of hann, boxcar"),
        ({"peaks": -1}, "peaks must be an integer >= 0"),
        ({"peaks": 2.5}, "peaks must be an integer >= 0"),
        ({"prominence": 1.5}, "prominence must be a fraction"),
    ],
)
def test_bad_spectrum_input_is_named(kwargs, message):
    arguments = {"signal": sine(1.0, 50.0), "sample_rate": RATE} | kwargs
    with pytest.raises(ValueError, match=message):
        amplitude_spectrum(**arguments)


# --- peaks above the local noise floor ----------------------------------------------------------


def test_a_tone_70_db_down_is_a_peak_and_the_side_lobes_are_not():
    # Hann-windowed sine between bins, and one 70 dB smaller: exactly the two tones
    small = 10 ** (-70 / 20)
    signal = sine(1.0, 100.27, 0.3) + sine(small, 161.6, 1.0)
    s = amplitude_spectrum(signal, RATE, peaks=10)
    # the large tone's leakage (1.8e-7 of it, 122 bins away) biases the small one's refinement
    assert s.peak_frequency.tolist() == pytest.approx([100.27, 161.6], abs=1e-3)
    assert s.peak_amplitude.tolist() == pytest.approx([1.0, small], rel=1e-3)
    assert np.all(s.peak_height_db >= 20.0) and s.peak_floor.shape == (2,)
    # without the small tone: one peak, however many are asked for
    alone = amplitude_spectrum(sine(1.0, 100.27, 0.3), RATE, peaks=10)
    assert alone.peak_frequency.tolist() == pytest.approx([100.27], abs=1e-6)


def test_a_small_resonance_beside_the_1x_line_of_the_opening_force():
    # 92 N at 1x (800 r/min) and 0.013 N at 97 Hz over a steady window of 2.5 s at 20 kHz,
    # over a noise floor 1e-6 N: the 5 %-of-the-largest rule dropped the second one
    rate = 20000.0
    t = np.arange(50000) / rate
    rng = np.random.default_rng(7)
    signal = (2000.0 + 92.0 * np.cos(2 * math.pi * 13.333 * t) + 0.013 * np.cos(2 * math.pi * 97.3 * t)
              + 1e-6 * rng.standard_normal(t.size))
    s = amplitude_spectrum(signal, rate, signal_units="N")
    assert s.peak_frequency.tolist() == pytest.approx([13.333, 97.3], abs=1e-3)
    assert s.peak_amplitude[1] == pytest.approx(0.013, rel=1e-3)
    assert s.units["amplitude"] == "N" and s.units["peak_amplitude"] == "N"
    assert amplitude_spectrum(signal, rate, prominence=0.05).peak_frequency.size == 1


def test_noise_alone_has_no_peaks_and_a_near_tone_clears_the_leakage():
    rng = np.random.default_rng(3)
    assert amplitude_spectrum(rng.standard_normal(TIME.size), RATE, peaks=10).peak_frequency.size == 0
    # 40 dB down, 10 bins away from a tone between bins: above its side lobes (-64 dB there)
    signal = sine(1.0, 200.25) + sine(0.01, 205.25)
    s = amplitude_spectrum(signal, RATE, peaks=10)
    # found; its refined frequency carries the large tone's leakage (4 % of it): a tenth of a bin
    assert s.peak_frequency.tolist() == pytest.approx([200.25, 205.25], abs=0.05)


@pytest.mark.parametrize(("kwargs", "message"), [
    ({"threshold_db": -1.0}, "threshold_db must be non-negative"),
    ({"floor_bins": 2}, "floor_bins must be an integer >= 3"),
    ({"dynamic_range_db": 0.0}, "dynamic_range_db must be positive"),
])
def test_bad_peak_options_are_named(kwargs, message):
    with pytest.raises(ValueError, match=message):
        amplitude_spectrum(sine(1.0, 50.0), RATE, **kwargs)


def test_the_window_weighted_mean_leaves_no_spurious_dc_line():
    # 13.33 periods of a 86 N tone on 2000 N: the plain mean is off by ~1 N, which showed as a
    # DC line of that size; the Hann-weighted mean is off by the window's leakage only
    t = np.arange(20001) / 20000.0
    s = amplitude_spectrum(2000.0 + 86.0 * np.cos(2 * math.pi * 13.3333 * t + 0.4), 20000.0)
    assert s.amplitude[0] < 1e-12 * 86.0
    assert s.amplitude[1] < 1e-4 * 86.0   # the tone's own side lobe 12 bins away (6e-3 N)
    # its negative-frequency image 27 bins away pulls the refined peak by 1.4e-5
    assert s.peak_amplitude[0] == pytest.approx(86.0, rel=1e-4)

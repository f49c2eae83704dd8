"""One-sided amplitude spectrum of a sampled signal, with its largest peaks.

The amplitude is window-corrected so that a sine of amplitude A on a frequency bin shows A. A peak
between two bins is refined on the windowed discrete-time Fourier transform (DTFT) itself: its
magnitude is maximised over a continuous frequency within a bin of the FFT peak. For an isolated
sine that maximum lies at the sine's frequency and equals A/2 * sum(window) (up to the leakage
of the other components), so both the peak frequency and the peak amplitude come out right even
half-way between bins, where the plain FFT bins of a Hann window read 15 % low.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from dynamics.validation import positive

# scipy.signal and scipy.optimize are imported where they are used: together they take about a
# second to import, which every workflow job would pay just to read its config.

#: Window names accepted by `amplitude_spectrum`.
WINDOWS = ("hann", "boxcar")


@dataclass(frozen=True, eq=False)
class Spectrum:
    """Amplitude spectrum of a real signal.

    frequency: (bins,) Hz, 0 to the Nyquist frequency; amplitude: (bins,) one-sided amplitude in
    the signal's units; peak_frequency (Hz), peak_amplitude (signal units): the refined peaks,
    largest first; window: the window name; sample_rate: Hz.
    """

    frequency: np.ndarray
    amplitude: np.ndarray
    peak_frequency: np.ndarray
    peak_amplitude: np.ndarray
    window: str
    sample_rate: float


def amplitude_spectrum(signal, sample_rate: float, window: str = "hann", remove_mean: bool = True,
                       peaks: int = 5, prominence: float = 0.05) -> Spectrum:
    """Spectrum of `signal` (1-D, sampled at `sample_rate` Hz) and its `peaks` largest peaks.

    remove_mean: subtract the mean first (a large constant, such as the mean opening force, would
    otherwise leak into the low bins). A peak is a local maximum of the amplitude whose
    prominence is at least `prominence` times the highest such maximum; the default 0.05 rejects the
    side lobes of the Hann window (at most 0.027 of their main lobe). The `peaks` largest such
    peaks are returned (fewer if there are fewer), with the refined frequency and amplitude.
    """
    values = np.asarray(signal, dtype=float)
    if values.ndim != 1 or values.size < 4:
        raise ValueError(f"signal must be 1-D with at least 4 samples, got shape {values.shape}")
    if not np.all(np.isfinite(values)):
        raise ValueError("signal must be finite; it contains NaN or inf")
    sample_rate = positive("sample_rate", sample_rate)
    if window not in WINDOWS:
        raise ValueError(f"window must be one of {', '.join(WINDOWS)}, got {window!r}")
    if isinstance(peaks, bool) or not isinstance(peaks, (int, np.integer)) or peaks < 0:
        raise ValueError(f"peaks must be an integer >= 0, got {peaks!r}")
    if not (isinstance(prominence, (int, float)) and 0 <= prominence < 1):
        raise ValueError(f"prominence must be a fraction in [0, 1), got {prominence!r}")

    from scipy.signal import find_peaks, get_window

    if remove_mean:
        values = values - values.mean()
    weights = get_window(window, values.size)
    windowed = weights * values
    scale = 2.0 / weights.sum()
    amplitude = np.abs(np.fft.rfft(windowed)) * scale
    # DC and (even length) Nyquist bins have no negative-frequency twin: not doubled.
    amplitude[0] /= 2.0
    if values.size % 2 == 0:
        amplitude[-1] /= 2.0
    frequency = np.fft.rfftfreq(values.size, d=1.0 / sample_rate)

    peak_frequency, peak_amplitude = np.empty(0), np.empty(0)
    found, properties = find_peaks(amplitude, prominence=0.0)
    if peaks and found.size:
        found = found[properties["prominences"] >= prominence * amplitude[found].max()]
        found = found[np.argsort(amplitude[found])[::-1][:peaks]]
        refined = [_refine(windowed, sample_rate, frequency[k], frequency[1]) for k in found]
        peak_frequency = np.array([f for f, _ in refined])
        peak_amplitude = np.array([abs(x) * scale for _, x in refined])
    return Spectrum(frequency, amplitude, peak_frequency, peak_amplitude, window, sample_rate)


def _refine(windowed: np.ndarray, sample_rate: float, bin_frequency: float, resolution: float):
    """Frequency (Hz) near `bin_frequency` where |DTFT| is largest, and the DTFT there.

    The nearest bin to an isolated tone is its FFT maximum, so the tone lies within half a bin;
    searching 0.6 bin either side stays inside the main lobe even of the boxcar (+-1 bin).
    """
    from scipy.optimize import minimize_scalar

    n = np.arange(windowed.size) / sample_rate
    # Demodulate once so that each evaluation only rotates by the small offset.
    shifted = windowed * np.exp(-2j * np.pi * bin_frequency * n)

    def dtft(offset: float) -> complex:
        return np.dot(shifted, np.exp(-2j * np.pi * offset * n))

    best = minimize_scalar(lambda offset: -abs(dtft(offset)), bounds=(-0.6 * resolution, 0.6 * resolution),
                           method="bounded", options={"xatol": 1e-9 * resolution})
    return bin_frequency + best.x, dtft(best.x)

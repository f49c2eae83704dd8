"""The sparsity pattern of the film's matrices, indexed once per mesh.

Every matrix of the film on one basis (the Reynolds operator, the Galerkin transport, its
upwinding, their derivatives) has its entries on the node pairs that share a cell and on the
diagonal. ``Pattern`` holds that CSR pattern with the positions of its entries, so that these
matrices are data arrays on one pattern: the upwinding picks an edge's two entries by position
(``fem.film.transport``), an assembly sums cell entries into positions
(``fem.film.assembly.QuadCells``), and the solver's interior block in its elimination order is a
gather of positions computed once (``Pattern.block``) instead of a sparse slicing per solve
(``fem.film.jfo``).
"""

from __future__ import annotations

import weakref
from dataclasses import dataclass
from functools import cached_property

import numpy as np
from scipy.sparse import csr_matrix
from skfem import Basis

from .mesh import distinct, polar_shape

#: Interior orders whose blocks a pattern keeps (a film's fine grid is solved in one order; the
#: coarse levels have patterns of their own).
_BLOCKS_KEPT = 4


@dataclass(frozen=True, eq=False)
class Block:
    """The block of a pattern's matrices on the interior nodes in a given order, as CSC, and
    its coupling to the other nodes.

    indptr, indices: the CSC pattern of the block (interior numbering, rows sorted in each
    column). positions: the pattern's entry of each stored block entry. column_of_entry: the
    block column of each. diagonal: the block entry of each diagonal element, by node.
    coupling: the pattern's entries in an interior row and a non-interior column, with that
    row (interior numbering) and that column (node).
    """

    indptr: np.ndarray
    indices: np.ndarray
    positions: np.ndarray
    column_of_entry: np.ndarray
    diagonal: np.ndarray
    coupling: np.ndarray
    coupling_rows: np.ndarray
    coupling_columns: np.ndarray

    @property
    def size(self) -> int:
        return self.indptr.size - 1


class Pattern:
    """The CSR pattern of the diagonal and of the node pairs ``edges`` (2, n_edges; i < j, each
    once) both ways, on ``size`` nodes: ``indices``, ``indptr``, and the entry positions of the
    edges (``forward``: (i, j), ``backward``: (j, i)) and of the diagonal (``diagonal``, by node).
    """

    _of_basis: weakref.WeakKeyDictionary = weakref.WeakKeyDictionary()

    def __init__(self, size: int, edges: np.ndarray):
        edges = np.asarray(edges, dtype=np.int64).reshape(2, -1)
        nodes = np.arange(size, dtype=np.int64)
        keys = np.concatenate((edges[0] * size + edges[1], edges[1] * size + edges[0],
                               nodes * size + nodes))
        order = np.argsort(keys)
        position = np.empty_like(order)
        position[order] = np.arange(order.size)
        rows, columns = np.divmod(keys[order], size)
        self._hold(size, rows, columns, *np.split(position, (edges.shape[1], 2 * edges.shape[1])))
        self._slots = None

    def _hold(self, size, rows, columns, forward, backward, diagonal):
        """The pattern of the entries (``rows``, ``columns``), sorted by row and column, and the
        positions of the edges both ways and of the diagonal."""
        self.size, self.rows = size, rows
        # the index type scipy would choose, so that a matrix on the pattern shares its arrays
        index = np.int32 if rows.size < np.iinfo(np.int32).max else np.int64
        self.indices = columns.astype(index)
        self.indptr = np.concatenate(([0], np.cumsum(np.bincount(rows, minlength=size)))
                                     ).astype(index)
        self.forward, self.backward, self.diagonal = forward, backward, diagonal
        self.edges = np.vstack((rows[forward], columns[forward]))
        self._blocks: dict[bytes, Block] = {}

    @classmethod
    def polar(cls, radial: int, circumferential: int) -> Pattern:
        """The pattern of the polar grid of ``radial`` × ``circumferential`` cells
        (``fem.film.mesh.polar_grid``: node j·circumferential + k on circle j at angle k), built
        from the grid's structure rather than from its cells: every node couples with the
        nodes one circle and one angle step away (nine, six on r_i and r_o). The same pattern
        as ``Pattern.of`` its basis, entry for entry."""
        if circumferential < 3:
            raise ValueError(f"a polar grid has at least 3 angles, got {circumferential}")
        size = (radial + 1) * circumferential
        steps = np.array([(dj, dk) for dj in (-1, 0, 1) for dk in (-1, 0, 1)])  # by slot
        # a row's columns ascend with the circle step, then with the angle, which is k - 1,
        # k, k + 1 but for the first angle (k + 1 wraps round to the end) and the last (k - 1
        # wraps round to the start): the rank of each slot among a row's nine, by angle class
        angle_rank = np.array([[2, 0, 1], [0, 1, 2], [1, 2, 0]])  # k = 0, inner k, k = C - 1
        angle_class = np.ones(circumferential, dtype=np.int64)
        angle_class[0], angle_class[-1] = 0, 2
        circle_present = np.ones((radial + 1, 3), dtype=bool)
        circle_present[0, 0] = circle_present[-1, 2] = False
        count = 3 * circle_present.sum(axis=1)  # entries per row, by circle
        first = np.concatenate(([0], np.cumsum(np.repeat(count, circumferential))[:-1]))
        # rank of each slot among the row's present ones: the circle steps present before it
        circle_rank = np.cumsum(circle_present, axis=1) - circle_present
        rank = (3 * circle_rank[:, None, :, None]
                + angle_rank[angle_class][None, :, None, :]).reshape(size, 9)
        present = np.repeat(circle_present, 3, axis=1)[:, None, :].repeat(
            circumferential, axis=1).reshape(size, 9)
        slots = np.where(present, first.reshape(size, 1) + rank, -1)
        circle = np.arange(radial + 1)[:, None, None] + steps[:, 0]
        angle = (np.arange(circumferential)[:, None] + steps[:, 1]) % circumferential
        neighbour = (circle * circumferential + angle[None]).reshape(size, 9)
        entries = slots[present]
        nnz = entries.size
        columns, slot_of_entry = np.empty(nnz, dtype=np.int64), np.empty(nnz, dtype=np.int64)
        columns[entries] = neighbour[present]
        slot_of_entry[entries] = np.nonzero(present)[1]
        rows = np.repeat(np.arange(size, dtype=np.int64), np.repeat(count, circumferential))
        forward = np.flatnonzero(columns > rows)
        backward = slots[columns[forward], 8 - slot_of_entry[forward]]
        pattern = cls.__new__(cls)
        pattern._hold(size, rows, columns, forward, backward, slots[:, 4])
        pattern._slots = (slots, circumferential)
        return pattern

    @cached_property
    def _keys(self) -> np.ndarray:
        """row × size + column of every entry, ascending."""
        return self.rows * self.size + self.indices

    @classmethod
    def of(cls, basis: Basis) -> Pattern:
        """The pattern of the node pairs sharing a cell of ``basis``, built on first use and kept
        as long as the basis."""
        pattern = cls._of_basis.get(basis)
        shape = polar_shape(basis.mesh) if pattern is None else None
        if shape is not None and basis.N == basis.mesh.nvertices:
            pattern = cls._of_basis[basis] = cls.polar(*shape)
        elif pattern is None:
            corners = basis.element_dofs
            pairs = np.hstack([np.sort(corners[[i, j]], axis=0)
                               for i in range(corners.shape[0])
                               for j in range(i + 1, corners.shape[0])]).astype(np.int64)
            keys = distinct(pairs[0] * basis.N + pairs[1])
            pattern = cls._of_basis[basis] = cls(basis.N, np.vstack(np.divmod(keys, basis.N)))
        return pattern

    @classmethod
    def covering(cls, *matrices) -> Pattern:
        """The pattern of the stored off-diagonal entries of ``matrices`` (square, one size),
        made symmetric, with the diagonal."""
        size = matrices[0].shape[0]
        pairs = []
        for matrix in matrices:
            entries = matrix.tocoo()
            off = entries.row != entries.col
            low = np.minimum(entries.row[off], entries.col[off]).astype(np.int64)
            pairs.append(low * size + np.maximum(entries.row[off], entries.col[off]))
        keys = distinct(np.concatenate(pairs))
        return cls(size, np.vstack(np.divmod(keys, size)))

    @property
    def nnz(self) -> int:
        return self.indices.size

    def position(self, rows: np.ndarray, columns: np.ndarray) -> np.ndarray:
        """The entry positions of the pairs (rows, columns); ValueError if one is not in the
        pattern."""
        keys = np.asarray(rows, dtype=np.int64) * self.size + np.asarray(columns)
        found = np.minimum(np.searchsorted(self._keys, keys), self.nnz - 1)
        if not np.array_equal(self._keys[found], keys):
            raise ValueError("matrix entries outside the pattern of the cells' node pairs")
        return found

    def cell_positions(self, cells: np.ndarray) -> np.ndarray:
        """The entry positions of every (test, trial) pair of corners of every cell, shape
        (corners², cells) in the order (test, trial): where the cell matrices of ``cells``
        (corners, cells) land. On a polar grid's pattern (``polar``; ``cells`` its cells, as
        ``fem.film.mesh.polar_grid`` numbers them) from the steps between the corners, else by
        ``position``."""
        corners = cells.shape[0]
        if self._slots is None:
            return self.position(np.repeat(cells, corners, axis=0).ravel(),
                                 np.tile(cells, (corners, 1)).ravel()).reshape(corners ** 2, -1)
        slots, circumferential = self._slots
        if cells.shape != (4, self.size - circumferential):
            raise ValueError("the cells of a polar grid's pattern are the grid's own")
        # the corners a, b, c, d of cell (j, k) at (j, k), (j + 1, k), (j + 1, k + 1), (j, k + 1)
        offsets = np.array([(0, 0), (1, 0), (1, 1), (0, 1)])
        step = offsets[None, :, :] - offsets[:, None, :]  # (test, trial, circle and angle)
        slot = (3 * (step[..., 0] + 1) + step[..., 1] + 1).reshape(-1)
        return slots[np.repeat(cells, corners, axis=0), slot[:, None]]

    def data(self, matrix) -> np.ndarray:
        """The entries of the sparse ``matrix`` at the pattern's positions (0 where it stores
        none); ValueError if it stores one off the pattern."""
        matrix = csr_matrix(matrix)
        if (matrix.indices.size == self.nnz and np.array_equal(matrix.indptr, self.indptr)
                and np.array_equal(matrix.indices, self.indices)):
            return np.asarray(matrix.data, dtype=float)
        entries = matrix.tocoo()
        return np.bincount(self.position(entries.row, entries.col), entries.data, self.nnz)

    def matrix(self, data: np.ndarray) -> csr_matrix:
        """The CSR matrix of ``data`` on the pattern."""
        return csr_matrix((data, self.indices, self.indptr), shape=(self.size, self.size))

    def block(self, interior: np.ndarray, keep: bool = True) -> Block:
        """The ``Block`` of the nodes ``interior``, in that order, kept for the last few orders
        (``keep``: False for an order that passes, e.g. the band of one of ``fem.film.jfo``'s
        settled sets, which would push the film's own order out)."""
        interior = np.asarray(interior)
        key = interior.tobytes()
        block = self._blocks.get(key)
        if block is None:
            block = self._block(interior)
            if keep:
                if len(self._blocks) >= _BLOCKS_KEPT:
                    self._blocks.clear()
                self._blocks[key] = block
        return block

    def _block(self, interior: np.ndarray) -> Block:
        count = interior.size
        number = np.full(self.size, -1, dtype=np.int64)
        number[interior] = np.arange(count)
        row, column = number[self.rows], number[self.indices]
        inside = np.flatnonzero((row >= 0) & (column >= 0))
        inside = inside[np.argsort(column[inside] * count + row[inside], kind="stable")]
        block_rows, block_columns = row[inside], column[inside]
        coupling = np.flatnonzero((row >= 0) & (column < 0))
        return Block(
            indptr=np.concatenate(([0], np.cumsum(np.bincount(block_columns, minlength=count)))
                                  ).astype(self.indptr.dtype),
            indices=block_rows.astype(self.indices.dtype),
            positions=inside, column_of_entry=block_columns,
            diagonal=np.flatnonzero(block_rows == block_columns),
            coupling=coupling, coupling_rows=row[coupling],
            coupling_columns=self.indices[coupling].astype(np.int64))

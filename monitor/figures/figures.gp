# Renders the paper's Figures 2-6 from one vehicle's CSV recording.
# Call: gnuplot -e "csv='vehicle_0.csv'; out='prefix'; title_tag='vehicle 0'" figures.gp
# Writes prefix_fig2_trajectory.png ... prefix_fig6_inputs.png.
set datafile separator ','
set datafile columnheaders
set terminal pngcairo size 900,640 enhanced font 'DejaVu Sans,11' linewidth 1.5
set grid
set key top right

# Fig. 2: 3-D trajectory against the reference.
set output out.'_fig2_trajectory.png'
set title sprintf("Fig. 2: quadrotor trajectory in 3-D (%s)", title_tag)
set xlabel 'x [m]'
set ylabel 'y [m]'
set zlabel 'z [m]' rotate by 90
set view 60, 30
set ticslevel 0
splot csv using (column("pd_x")):(column("pd_y")):(column("pd_z")) with lines lw 2 dt 2 lc rgb '#d62728' title 'reference p_d', \
      csv using (column("p_x")):(column("p_y")):(column("p_z")) with lines lc rgb '#1f77b4' title 'quadrotor p'
unset zlabel

# Fig. 3: |dp| and |p~|.
set output out.'_fig3_errors.png'
set title sprintf("Fig. 3: norms of the position error Δp and observation error p̃ (%s)", title_tag)
set xlabel 't [s]'
set ylabel 'error norm [m]'
plot csv using (column("t")):(column("err_p")) with lines lc rgb '#1f77b4' title '||Δp|| = ||p_d - p||', \
     csv using (column("t")):(column("err_p_obs")) with lines lc rgb '#d62728' title '||p̃|| = ||p - p̂||'

# Fig. 4: quaternion error.
set output out.'_fig4_attitude.png'
set multiplot layout 2,1 title sprintf("Fig. 4: unit-quaternion error ΔQ = Q^{-1} ⊗ Q_d (%s)", title_tag)
set title '(a) scalar part'
set xlabel 't [s]'
set ylabel 'Δη [-]'
plot csv using (column("t")):(column("dq_eta")) with lines lc rgb '#1f77b4' notitle
set title '(b) norm of the vector part'
set ylabel '||Δε|| [-]'
plot csv using (column("t")):(column("dq_eps")) with lines lc rgb '#d62728' notitle
unset multiplot

# Fig. 5: estimated inertia parameters.
set output out.'_fig5_theta.png'
set title sprintf("Fig. 5: estimated inertial parameters θ̂ (%s)", title_tag)
set xlabel 't [s]'
set ylabel 'θ̂ [kg m^2]'
plot csv using (column("t")):(column("theta_hat_1")) with lines title 'θ̂_1 (true J_{xx} = 0.01)', \
     csv using (column("t")):(column("theta_hat_2")) with lines title 'θ̂_2 (true J_{yy} = 0.05)', \
     csv using (column("t")):(column("theta_hat_3")) with lines title 'θ̂_3 (true J_{zz} = 0.05)'

# Fig. 6: control inputs.
set output out.'_fig6_inputs.png'
set multiplot layout 2,1 title sprintf("Fig. 6: control inputs (%s)", title_tag)
set title '(a) total thrust'
set xlabel 't [s]'
set ylabel 'T [N]'
plot csv using (column("t")):(column("thrust")) with lines lc rgb '#1f77b4' notitle
set title '(b) norm of the input torque'
set ylabel '||τ|| [N m]'
plot csv using (column("t")):(column("tau_norm")) with lines lc rgb '#d62728' notitle
unset multiplot
